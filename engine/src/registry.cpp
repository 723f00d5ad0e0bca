// Every built-in law keyword, one registration line each. To add a law: one new file in
// contact/ (or body/) with its class and entry function, one declaration in contact/laws.h,
// one line here.
#include <rampart/engine/registry.h>

#include <fmt/format.h>
#include <rampart/engine/error.h>

#include "contact/laws.h"

namespace rampart::engine {

const LawRegistry& LawRegistry::builtin() {
  static const LawRegistry registry = [] {
    LawRegistry r;
    r.add(laws::normal_hertz());
    r.add(laws::normal_linear());
    r.add(laws::damping_restitution());
    r.add(laws::damping_mass_restitution());
    r.add(laws::damping_none());
    r.add(laws::tangential_mindlin());
    r.add(laws::tangential_linear());
    r.add(laws::tangential_none());
    r.add(laws::rolling_cdt());
    r.add(laws::rolling_epsd2());
    r.add(laws::cohesion_sjkr());
    r.add(laws::body_air_drag());
    r.add(laws::body_viscous_drag());
    r.add(laws::body_local_damping());
    return r;
  }();
  return registry;
}

void LawRegistry::add(LawEntry entry) {
  for (const auto& e : laws_) {
    if (e.kind == entry.kind && e.name == entry.name) {
      throw Error(fmt::format("{} law '{}' is registered twice", to_string(entry.kind), entry.name));
    }
  }
  laws_.push_back(std::move(entry));
}

void LawRegistry::add(BodyForceEntry entry) {
  for (const auto& e : body_forces_) {
    if (e.name == entry.name) throw Error(fmt::format("body force '{}' is registered twice", entry.name));
  }
  body_forces_.push_back(std::move(entry));
}

const LawEntry& LawRegistry::find(LawKind kind, const std::string& name, const std::string& owner) const {
  std::string names;
  for (const auto& e : laws_) {
    if (e.kind != kind) continue;
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw InputError(fmt::format("{}: unknown {} law '{}'; allowed: {}", owner, to_string(kind), name, names));
}

const BodyForceEntry& LawRegistry::find_body_force(const std::string& name) const {
  std::string names;
  for (const auto& e : body_forces_) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw InputError(fmt::format("unknown body force '{}'; allowed: {}", name, names));
}

}  // namespace rampart::engine
