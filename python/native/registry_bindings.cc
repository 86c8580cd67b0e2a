// The registry as Python sees it: every component (built-in and plugins') with its parameters and
// reported values, and plugin loading into this process's one registry.
#include <dlfcn.h>

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <stdexcept>

#include "core/plugin_loader.h"
#include "core/registry.h"
#include "python/native/bindings.h"

namespace nb = nanobind;

namespace rlbridge::python {
namespace {

const char* KindName(ComponentKind kind) { return kind == ComponentKind::kAgent ? "agent" : "environment"; }

nb::dict ParameterDict(const ParameterInfo& info) {
  nb::dict row;
  row["name"] = info.path;
  row["type"] = info.type;
  row["value"] = info.value;
  row["default"] = info.default_value;
  row["domain"] = info.domain;
  row["description"] = info.description;
  row["changeable"] = info.changeable == Changeable::kAnyTime ? "any time" : "before start";
  return row;
}

nb::dict ComponentDict(const ComponentInfo& info) {
  nb::dict row;
  row["kind"] = KindName(info.kind);
  row["name"] = info.name;
  row["description"] = info.description;
  row["problem_type"] = info.problem_type.FlagName();
  row["origin"] = info.origin.empty() ? std::string("built-in") : info.origin;
  auto component = Registry::Instance().Make(info.kind, info.name, info.problem_type);
  nb::list parameters;
  for (const ParameterInfo& parameter : component->Parameters().Describe()) parameters.append(ParameterDict(parameter));
  row["parameters"] = parameters;
  nb::list reported;
  for (const ReportedValue& value : component->Reported().All()) {
    nb::dict entry;
    entry["name"] = value.name;
    entry["description"] = value.description;
    entry["cadence"] = value.cadence == ValueCadence::kStep ? "step" : "episode";
    reported.append(entry);
  }
  row["reported"] = reported;
  return row;
}

// A plugin resolves rlbridge's symbols against the process's global scope (dlopen RTLD_NOW), but
// Python loads extension modules RTLD_LOCAL: their symbols stay invisible to later libraries. The
// rlbridge executable exports its symbols (ENABLE_EXPORTS); the module's equivalent is reopening
// itself RTLD_NOLOAD | RTLD_GLOBAL, which promotes the loaded module to global scope.
void ExportOwnSymbols() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ExportOwnSymbols), &info) == 0 || !info.dli_fname)
    throw std::runtime_error("rlbridge._native cannot find its own file to export its symbols to plugins");
  if (!dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL))
    throw std::runtime_error(std::string("rlbridge._native cannot export its symbols to plugins: ") + dlerror());
}

}  // namespace

void BindRegistry(nb::module_& module) {
  nb::register_exception_translator([](const std::exception_ptr& error, void*) {
    try {
      std::rethrow_exception(error);
    } catch (const PluginError& plugin_error) {
      PyErr_SetString(PyExc_ValueError, plugin_error.what());
    }
  });
  module.def(
      "components",
      [](const std::string& kind) {
        nb::list rows;
        const auto& registry = Registry::Instance();
        if (kind != "agent" && kind != "environment" && kind != "all")
          throw std::invalid_argument("kind '" + kind + "' is not one of agent|environment|all");
        if (kind != "environment")
          for (const ComponentInfo& info : registry.Agents()) rows.append(ComponentDict(info));
        if (kind != "agent")
          for (const ComponentInfo& info : registry.Environments()) rows.append(ComponentDict(info));
        return rows;
      },
      nb::arg("kind") = "all",
      "Every registered component of that kind (agent, environment or all): name, description, "
      "problem type, origin (built-in or the plugin's file), parameters and reported values.");
  module.def(
      "load_plugin",
      [](const std::string& file) {
        ExportOwnSymbols();
        const LoadedPlugin& plugin = LoadPlugin(file);
        std::vector<std::string> names;
        for (const ComponentInfo& info : plugin.components) names.push_back(info.name);
        return names;
      },
      nb::arg("file"), "Loads a plugin's components into the registry (as `rlbridge --plugin FILE`); returns their names.");
  module.def(
      "plugins_on_search_path",
      [](const std::string& search_path) {
        std::vector<std::string> files;
        for (const auto& file : PluginsOnSearchPath(search_path)) files.push_back(file.string());
        return files;
      },
      nb::arg("search_path"), "The lib*.so files of a colon-separated RLBRIDGE_PLUGIN_PATH value.");
}

}  // namespace rlbridge::python
