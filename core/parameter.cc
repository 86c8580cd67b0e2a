#include "core/parameter.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace rlbridge {

ParameterBase::ParameterBase(Parametrized* owner, std::string name, std::string description, Changeable changeable)
    : name_(std::move(name)), description_(std::move(description)), changeable_(changeable) {
  owner->Parameters().Add(this);
}

namespace parameter_text {

// Shortest text that reads back to the same double ("0.1", "1e-05"), whatever the locale.
std::string Format(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}
std::string Format(int value) { return std::to_string(value); }
std::string Format(bool value) { return value ? "true" : "false"; }
std::string Format(const std::string& value) { return value; }

namespace {
std::string_view Trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}
template <class T>
T ParseNumber(std::string_view text, const char* what) {
  std::string_view trimmed = Trim(text);
  if (!trimmed.empty() && trimmed.front() == '+') trimmed.remove_prefix(1);  // from_chars refuses '+'
  T value{};
  auto [end, error] = std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), value);
  if (error == std::errc::result_out_of_range)
    throw ParameterError("'" + std::string(text) + "' is out of the range of " + what);
  if (error != std::errc() || end != trimmed.data() + trimmed.size() || trimmed.empty())
    throw ParameterError("'" + std::string(text) + "' is not " + what);
  return value;
}
}  // namespace

double ParseDouble(std::string_view text) { return ParseNumber<double>(text, "a number"); }
int ParseInt(std::string_view text) { return ParseNumber<int>(text, "an integer"); }
bool ParseBool(std::string_view text) {
  std::string_view trimmed = Trim(text);
  if (trimmed == "true" || trimmed == "1" || trimmed == "yes" || trimmed == "on") return true;
  if (trimmed == "false" || trimmed == "0" || trimmed == "no" || trimmed == "off") return false;
  throw ParameterError("'" + std::string(text) + "' is not true or false");
}
std::string ParseString(std::string_view text) { return std::string(text); }

}  // namespace parameter_text

void ParameterSet::Add(ParameterBase* parameter) {
  if (Find(parameter->Name()))
    throw std::logic_error("parameter '" + parameter->Name() + "' declared twice in one component");
  parameters_.push_back(parameter);
}

void ParameterSet::AddChild(std::string name, Parametrized* child) { children_.emplace_back(std::move(name), child); }

ParameterBase* ParameterSet::Find(std::string_view path) const {
  for (ParameterBase* parameter : parameters_)
    if (parameter->Name() == path) return parameter;
  auto dot = path.find('.');
  if (dot == std::string_view::npos) return nullptr;
  for (const auto& [name, child] : children_)
    if (name == path.substr(0, dot)) return child->Parameters().Find(path.substr(dot + 1));
  return nullptr;
}

ParameterBase& ParameterSet::Resolve(std::string_view path, std::string_view owner_label) const {
  if (ParameterBase* parameter = Find(path)) return *parameter;
  std::vector<std::string> valid = Paths();
  std::string message = "no parameter '" + std::string(path) + "' on " + std::string(owner_label);
  if (valid.empty()) throw ParameterError(message + " (it has no parameters)");
  if (auto closest = ClosestName(path, valid)) message += "; did you mean '" + *closest + "'?";
  std::string list;
  for (const auto& name : valid) list += (list.empty() ? "" : ", ") + name;
  throw ParameterError(message + " (" + list + ")");
}

std::vector<ParameterInfo> ParameterSet::Describe(const std::string& prefix) const {
  std::vector<ParameterInfo> infos;
  for (const ParameterBase* p : parameters_)
    infos.push_back({prefix + p->Name(), std::string(p->TypeName()), p->ValueText(), p->DefaultText(), p->DomainText(),
                     p->Description(), p->WhenChangeable()});
  for (const auto& [name, child] : children_) {
    auto nested = child->Parameters().Describe(prefix + name + ".");
    infos.insert(infos.end(), nested.begin(), nested.end());
  }
  return infos;
}

void ParameterSet::CopyValuesFrom(const ParameterSet& other) {
  for (ParameterBase* p : parameters_)
    if (const ParameterBase* source = other.Find(p->Name())) p->SetText(source->ValueText());
  for (auto& [name, child] : children_)
    for (const auto& [other_name, other_child] : other.children_)
      if (name == other_name) child->Parameters().CopyValuesFrom(other_child->Parameters());
}

std::vector<std::string> ParameterSet::Paths() const {
  std::vector<std::string> paths;
  for (const ParameterBase* p : parameters_) paths.push_back(p->Name());
  for (const auto& [name, child] : children_)
    for (const auto& nested : child->Parameters().Paths()) paths.push_back(name + "." + nested);
  return paths;
}

namespace {
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::optional<std::string> ClosestName(std::string_view wrong, const std::vector<std::string>& candidates) {
  // A suggestion more than a third of the word away is noise rather than help.
  const std::size_t tolerance = std::max<std::size_t>(2, wrong.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = tolerance + 1;
  for (const auto& candidate : candidates) {
    std::size_t distance = EditDistance(wrong, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace rlbridge
