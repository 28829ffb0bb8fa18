// What every contact-law part sees: the per-pair coefficients the neighbour list caches (each
// field computed by the part that uses it), the shape of a pair the parts' recipes read, the
// scene keys a part may declare, and the type lists the registry composes laws from.
#pragma once

#include <optional>

#include "engine/contact/pair_coeffs.hpp"

namespace gs::engine::contact {

/// What a part's per-pair recipe reads about a pair (grain-grain, grain-wall particle, or
/// grain-flat wall, where R_eff = R_i and m_eff = m_i).
struct PairShape {
    double reff;  // R_i R_j / (R_i + R_j), cm
    double rmin;  // min(R_i, R_j), cm
    double m_dyn; // m_i m_j / (m_i + m_j); m_i against a kinematic wall particle or plane, g
    double m_tan; // m_eff of the tangential terms (m_i at walls with wall_meff: grain), g
    bool wall;    // a grain-wall contact (wall particle or flat wall)
};

/// A scene key a part declares (the schema adds it, scene_yaml.cpp): `key` (a number >= lo, or
/// > lo when lo_open) sets `grain`; `wall_key`, if not null, takes a number or "same" and sets
/// `wall` (the value at grain-wall contacts; empty: the grain-grain one). Both are left out of
/// the canonical scene text at their defaults, so that scenes without them keep their text.
/// `unit` and `doc` document `key`, `wall_doc` the wall key, in the scene's key table (`study
/// keys`, docs/scene-file.md).
template <class Params>
struct ParamKey {
    const char* key;      // e.g. "material.mu_roll"
    const char* wall_key; // e.g. "container.material.mu_roll", or nullptr
    double lo;
    bool lo_open;
    double Params::*grain;
    std::optional<double> Params::*wall;
    const char* unit;     // "" for none
    const char* doc;      // what the key means (one sentence)
    const char* wall_doc; // what the wall key means, or nullptr
};

template <class... Ts>
struct TypeList {};

} // namespace gs::engine::contact
