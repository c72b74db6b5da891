#include "modus/skills/skill_registry.hpp"

#include <stdexcept>

namespace modus {

void SkillRegistry::add(const std::string& name, SkillFactory make) {
  for (auto& [n, f] : entries_)
    if (n == name) {
      f = std::move(make);
      return;
    }
  entries_.emplace_back(name, std::move(make));
}

bool SkillRegistry::has(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.first == name) return true;
  return false;
}

std::vector<std::string> SkillRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.first);
  return out;
}

std::unique_ptr<Skill> SkillRegistry::make(const std::string& name, const SkillContext& context) const {
  for (const auto& e : entries_)
    if (e.first == name) return e.second(context);
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.first;
  throw std::invalid_argument("no skill named '" + name + "' is registered (" + known + ")");
}

}  // namespace modus
