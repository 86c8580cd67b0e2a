# core/runs/: several runs of one setting on a thread pool, and their aggregate (CSV and LaTeX).
add_library(rlbridge_runs
  aggregate.cc
  parallel_runs.cc
  run_files.cc
  run_series.cc
  student_t.cc
)
target_link_libraries(rlbridge_runs PUBLIC rlbridge_core rlbridge_reporting Threads::Threads)
