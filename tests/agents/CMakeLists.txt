# agents/ and agents/tools/ tests.
rlbridge_add_test(agents_tools_test SOURCES mlp_test.cc samplers_test.cc LIBS rlbridge_agent_tools LABELS unit)
rlbridge_add_test(agents_tabular_test SOURCES tabular_test.cc LIBS rlbridge_agents rlbridge_core LABELS unit)
rlbridge_add_test(agents_actor_critic_test SOURCES actor_critic_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
# serve-agent with tabular agents on int32-wide and multi-dimensional task specs, in process.
rlbridge_add_test(agents_serve_test SOURCES serve_agent_test.cc
  LIBS rlbridge_proxies rlbridge_agents rlbridge_environments LABELS unit)
# The actor-critics against dotRL's traces on cart-pole swing-up and robot weightlifting.
rlbridge_add_test(agents_golden_test SOURCES golden_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
# Own binary: it replaces operator new and malloc to count the actor-critics' allocations per step.
rlbridge_add_test(agents_allocation_test SOURCES allocation_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS allocation)
# The actor-critic with experience replay: replay memory, truncated lambda-estimate, replayed updates.
rlbridge_add_test(agents_acer_test SOURCES acer_test.cc
  LIBS rlbridge_agents rlbridge_environments rlbridge_core LABELS unit)
