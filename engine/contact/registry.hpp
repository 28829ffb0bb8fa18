// The closed list of contact-law instantiations and the one place that maps scene choices to
// them (style.md "registry"). The law is chosen once at set-up and visited outside the time loop.
#pragma once

#include <string>
#include <variant>

#include "engine/contact/laws.hpp"

namespace gs::engine::contact {

using ViscoHW = ContactLaw<Viscoelastic, ClampZero, HaffWerner>;
using ViscoHWNoClamp = ContactLaw<Viscoelastic, NoClamp, HaffWerner>;
using Visco = ContactLaw<Viscoelastic, ClampZero, NoTangential>;
using ViscoNoClamp = ContactLaw<Viscoelastic, NoClamp, NoTangential>;
using ElasticHW = ContactLaw<NoDamping, ClampZero, HaffWerner>;
using Elastic = ContactLaw<NoDamping, ClampZero, NoTangential>;

using AnyLaw = std::variant<ViscoHW, ViscoHWNoClamp, Visco, ViscoNoClamp, ElasticHW, Elastic>;

/// The law for a scene: damping iff gamma_n > 0; friction iff the scene asks for Haff-Werner
/// with mu > 0 and gamma_s > 0; the clamp policy only matters with damping (the elastic force is
/// never attractive).
inline AnyLaw select_law(bool damping, bool clamp_zero, bool friction) {
    if (damping) {
        if (friction) return clamp_zero ? AnyLaw{ViscoHW{}} : AnyLaw{ViscoHWNoClamp{}};
        return clamp_zero ? AnyLaw{Visco{}} : AnyLaw{ViscoNoClamp{}};
    }
    return friction ? AnyLaw{ElasticHW{}} : AnyLaw{Elastic{}};
}

/// Human-readable name of the chosen law, recorded in the run file.
inline std::string law_name(const AnyLaw& law) {
    static constexpr const char* names[] = {"hertz+viscoelastic+clamp0+haff_werner",
                                            "hertz+viscoelastic+haff_werner",
                                            "hertz+viscoelastic+clamp0",
                                            "hertz+viscoelastic",
                                            "hertz+haff_werner",
                                            "hertz"};
    return names[law.index()];
}

} // namespace gs::engine::contact
