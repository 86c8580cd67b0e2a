// The parts of the rlbridge._native module, each binding one area (python/native/*.cc).
#pragma once

#include <nanobind/nanobind.h>

#include "core/component.h"

namespace rlbridge::python {

// A component's parameter values now, path -> text (Environment.parameters, Agent.parameters).
nanobind::dict ParameterValues(const Component& component);

void BindRegistry(nanobind::module_& module);     // registry_bindings.cc
void BindEnvironments(nanobind::module_& module); // module.cc
void BindAgents(nanobind::module_& module);       // agent_bindings.cc: rlbridge.Agent, rlbridge.run

}  // namespace rlbridge::python
