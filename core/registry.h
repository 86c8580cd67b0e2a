// The list of agents and environments, filled by one registration line at the bottom of each
// component's source file:
//
//   RLBRIDGE_REGISTER_AGENT(QLearning, "q-learning", "tabular Q-learning (Watkins)");
//   RLBRIDGE_REGISTER_ENVIRONMENT(Grid, "grid", "grid world with walls and one goal");
//
// Registration runs in static initialisers, so the object file must reach the final link: agents/
// and environments/ are CMake OBJECT libraries (a static archive would let the linker drop files
// nothing references, and their registrations with them). A name may be registered once per problem
// type ("random" exists for all three).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "core/component.h"
#include "core/parameter.h"
#include "core/types.h"

namespace rlbridge {

enum class ComponentKind { kAgent, kEnvironment };

struct ComponentInfo {
  ComponentKind kind;
  std::string name;
  std::string description;
  ProblemType problem_type;
  // Empty for a built-in component; the file of the plugin that registered it otherwise.
  std::string origin = {};
};

class Registry {
 public:
  using Factory = std::unique_ptr<Component> (*)();

  static Registry& Instance();

  template <class T>
  bool AddAgent(std::string name, std::string description) {
    return Add(ComponentKind::kAgent, std::move(name), std::move(description), T::kProblemType, typeid(T),
               []() -> std::unique_ptr<Component> { return std::make_unique<T>(); });
  }
  template <class T>
  bool AddEnvironment(std::string name, std::string description) {
    return Add(ComponentKind::kEnvironment, std::move(name), std::move(description), T::kProblemType, typeid(T),
               []() -> std::unique_ptr<Component> { return std::make_unique<T>(); });
  }

  // Sorted by problem type, then name. With a problem type: only those that fit it.
  std::vector<ComponentInfo> Agents(std::optional<ProblemType> problem_type = {}) const;
  std::vector<ComponentInfo> Environments(std::optional<ProblemType> problem_type = {}) const;
  // Every name of that kind, once each (some exist for several problem types), sorted: for messages.
  std::vector<std::string> Names(ComponentKind kind) const;
  // Every registration with that name (one per problem type it exists for).
  std::vector<ComponentInfo> Find(ComponentKind kind, std::string_view name) const;
  // The parameters of a default instance, for listing. Throws std::invalid_argument if unknown.
  std::vector<ParameterInfo> ParametersOf(ComponentKind kind, std::string_view name, ProblemType problem_type) const;

  // Builds by name; throws std::invalid_argument listing the valid names if there is none of that
  // name and problem type.
  std::unique_ptr<Component> Make(ComponentKind kind, std::string_view name, ProblemType problem_type) const;
  template <class S, class A>
  std::unique_ptr<Agent<S, A>> MakeAgent(std::string_view name) const {
    return std::unique_ptr<Agent<S, A>>(
        static_cast<Agent<S, A>*>(Make(ComponentKind::kAgent, name, ProblemTypeOf<S, A>()).release()));
  }
  template <class S, class A>
  std::unique_ptr<Environment<S, A>> MakeEnvironment(std::string_view name) const {
    return std::unique_ptr<Environment<S, A>>(
        static_cast<Environment<S, A>*>(Make(ComponentKind::kEnvironment, name, ProblemTypeOf<S, A>()).release()));
  }

  // The registration of a component's class, or nullptr (an unregistered test double).
  const ComponentInfo* FindByClass(const Component& component) const;
  // A fresh default instance of the same class with the same parameter values, ParametersChanged()
  // called. Throws std::logic_error for an unregistered class.
  std::unique_ptr<Component> FreshCopyOf(const Component& component) const;

  // While a plugin loads (core/plugin_loader.h) its static initialisers' registrations are held
  // apart instead of applied: a refused plugin then leaves no trace, and a clash is reported by the
  // loader instead of thrown from a static initialiser (which would be std::terminate).
  void HoldRegistrations();
  std::vector<ComponentInfo> HeldRegistrations() const;
  // Applies every held registration with `origin`, or none: throws std::invalid_argument naming each
  // name that clashes with a registered one (and with whom) or that the batch holds twice.
  void ApplyHeldRegistrations(const std::string& origin);
  void DiscardHeldRegistrations();

 private:
  struct Entry {
    ComponentInfo info;
    std::type_index type;
    Factory make;
  };
  bool Add(ComponentKind kind, std::string name, std::string description, ProblemType problem_type,
           std::type_index type, Factory make);
  std::vector<ComponentInfo> List(ComponentKind kind, std::optional<ProblemType> problem_type) const;
  const Entry* FindEntry(ComponentKind kind, std::string_view name, ProblemType problem_type) const;

  std::vector<Entry> entries_;
  bool holding_ = false;
  std::vector<Entry> held_;
};

template <class S, class A>
std::unique_ptr<Environment<S, A>> Environment<S, A>::Clone() const {
  return std::unique_ptr<Environment<S, A>>(
      static_cast<Environment<S, A>*>(Registry::Instance().FreshCopyOf(*this).release()));
}

}  // namespace rlbridge

#define RLBRIDGE_REGISTRY_CONCAT2(a, b) a##b
#define RLBRIDGE_REGISTRY_CONCAT(a, b) RLBRIDGE_REGISTRY_CONCAT2(a, b)
// Type must be a single token or alias (write `using RandomIntAgent = RandomAgent<int, int>;`).
#define RLBRIDGE_REGISTER_AGENT(Type, name, description)                                \
  static const bool RLBRIDGE_REGISTRY_CONCAT(rlbridge_registered_agent_, __COUNTER__) = \
      ::rlbridge::Registry::Instance().AddAgent<Type>(name, description)
#define RLBRIDGE_REGISTER_ENVIRONMENT(Type, name, description)                                \
  static const bool RLBRIDGE_REGISTRY_CONCAT(rlbridge_registered_environment_, __COUNTER__) = \
      ::rlbridge::Registry::Instance().AddEnvironment<Type>(name, description)
