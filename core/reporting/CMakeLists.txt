# core/reporting/: report files (CSV) fed by the experiment's observer events. Needs only the
# header-only seam (reported_values.h, experiment_observer.h), not the rest of core.
add_library(rlbridge_reporting
  accumulator.cc
  csv_report.cc
  curve_bins.cc
  number_format.cc
  report_spec.cc
  report_trigger.cc
)
target_compile_features(rlbridge_reporting PUBLIC cxx_std_20)
