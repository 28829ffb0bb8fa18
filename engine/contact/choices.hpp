// What a scene needs to name a contact law without the parts' definitions: the tangential choice
// (an enum kept in the order of contact::TangentialChoices, which registry.hpp checks) and a box
// holding the parameters of the parts that declare scene keys (contact::PartParams, defined in
// registry.hpp). A scene includes this header instead of the registry, so that editing one
// contact part rebuilds the law units and their tests, not every unit that reads a scene.
#pragma once

#include "engine/core/box.hpp"

namespace gs::engine::contact {

/// The scene's material.tangential (docs/model.md §1.4, §1.4b, §1.4c), in the order of
/// TangentialChoices (registry.hpp): none; Haff-Werner with the consistent torque signs;
/// Haff-Werner with the paper's printed torque signs; Cundall-Strack; Haff-Werner with the
/// printed torque signs and the slip that makes them dissipative; the Hertz-Mindlin spring.
enum class TangentialLaw {
    none,
    haff_werner,
    haff_werner_paper,
    cundall_strack,
    haff_werner_paper_slip,
    mindlin
};

/// The scene-wide parameters of every part that declares scene keys (registry.hpp).
struct PartParams;

/// A PartParams held with value semantics (deep copies) behind a pointer, so that a type holding
/// one (MaterialSpec) does not need the parts' definitions. Instantiated in
/// engine/scene/scene_schema.cpp.
using PartParamsBox = Box<PartParams>;

} // namespace gs::engine::contact
