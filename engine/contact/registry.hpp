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
using ViscoCS = ContactLaw<Viscoelastic, ClampZero, CundallStrack>;
using ViscoCSNoClamp = ContactLaw<Viscoelastic, NoClamp, CundallStrack>;
using ElasticCS = ContactLaw<NoDamping, ClampZero, CundallStrack>;
using ViscoHWPaper = ContactLaw<Viscoelastic, ClampZero, HaffWernerPaper>;
using ViscoHWPaperNoClamp = ContactLaw<Viscoelastic, NoClamp, HaffWernerPaper>;
using ElasticHWPaper = ContactLaw<NoDamping, ClampZero, HaffWernerPaper>;

using AnyLaw =
    std::variant<ViscoHW, ViscoHWNoClamp, Visco, ViscoNoClamp, ElasticHW, Elastic, ViscoCS,
                 ViscoCSNoClamp, ElasticCS, ViscoHWPaper, ViscoHWPaperNoClamp, ElasticHWPaper>;

/// The tangential part a scene asks for (after the "does it have friction at all" decision).
enum class Friction { none, haff_werner, haff_werner_paper, cundall_strack };

/// The law for a scene: damping iff some contact has gamma_n > 0; the tangential part as asked
/// (the caller passes `none` when no contact has friction); the clamp policy only matters with
/// damping (the elastic force is never attractive).
inline AnyLaw select_law(bool damping, bool clamp_zero, Friction f) {
    switch (f) {
    case Friction::none:
        if (!damping) return Elastic{};
        return clamp_zero ? AnyLaw{Visco{}} : AnyLaw{ViscoNoClamp{}};
    case Friction::haff_werner:
        if (!damping) return ElasticHW{};
        return clamp_zero ? AnyLaw{ViscoHW{}} : AnyLaw{ViscoHWNoClamp{}};
    case Friction::haff_werner_paper:
        if (!damping) return ElasticHWPaper{};
        return clamp_zero ? AnyLaw{ViscoHWPaper{}} : AnyLaw{ViscoHWPaperNoClamp{}};
    case Friction::cundall_strack:
        if (!damping) return ElasticCS{};
        return clamp_zero ? AnyLaw{ViscoCS{}} : AnyLaw{ViscoCSNoClamp{}};
    }
    return Elastic{};
}

/// Haff-Werner friction or none (the laws of two-body probes and tests).
inline AnyLaw select_law(bool damping, bool clamp_zero, bool friction) {
    return select_law(damping, clamp_zero, friction ? Friction::haff_werner : Friction::none);
}

/// Human-readable name of the chosen law, recorded in the run file.
inline std::string law_name(const AnyLaw& law) {
    static constexpr const char* names[] = {"hertz+viscoelastic+clamp0+haff_werner",
                                            "hertz+viscoelastic+haff_werner",
                                            "hertz+viscoelastic+clamp0",
                                            "hertz+viscoelastic",
                                            "hertz+haff_werner",
                                            "hertz",
                                            "hertz+viscoelastic+clamp0+cundall_strack",
                                            "hertz+viscoelastic+cundall_strack",
                                            "hertz+cundall_strack",
                                            "hertz+viscoelastic+clamp0+haff_werner_paper",
                                            "hertz+viscoelastic+haff_werner_paper",
                                            "hertz+haff_werner_paper"};
    static_assert(std::size(names) == std::variant_size_v<AnyLaw>);
    return names[law.index()];
}

} // namespace gs::engine::contact
