// The per-pair coefficient recipe: the scene-wide parameters of every part and the pair shape
// (R_eff, m_eff) handed to each part's own recipe. The neighbour list stores what it returns
// (PairCoeffs per pair, the tangential part's per-contact constants per history slot).
#pragma once

#include <algorithm>

#include "engine/contact/registry.hpp"

namespace gs::engine::contact {

struct CoeffRecipe : Hertz::Params,
                     Viscoelastic::Params,
                     HaffWerner::Params,
                     CundallStrack::Params {
    bool wall_meff_grain = false; // m_eff of the tangential terms at walls: m_i, not the pair's
    PartParams parts;             // parts that declare their own scene keys (rolling)

    /// Grain i against j (a kinematic wall particle if `wall`).
    PairShape shape(double ri, double rj, double mi, double mj, bool wall) const {
        const double m_pair = mi * mj / (mi + mj);
        return {ri * rj / (ri + rj), std::min(ri, rj), wall ? mi : m_pair,
                (wall && wall_meff_grain) ? mi : m_pair, wall};
    }
    /// Grain against a flat wall: R_eff = R_i, m_eff = m_i (an immovable plane).
    static PairShape plane_shape(double ri, double mi) { return {ri, ri, mi, mi, true}; }

    PairCoeffs coeffs(const PairShape& s) const {
        PairCoeffs c{};
        Hertz::coeffs(*this, s, c);
        Viscoelastic::coeffs(*this, s, c);
        HaffWerner::coeffs(*this, s, c);
        return c;
    }
    PairCoeffs pair(double ri, double rj, double mi, double mj, bool wall) const {
        return coeffs(shape(ri, rj, mi, mj, wall));
    }
    PairCoeffs plane(double ri, double mi) const { return coeffs(plane_shape(ri, mi)); }
    /// The per-contact constants of tangential part Tan for a pair or a grain at a flat wall
    /// (read only by laws with a contact history).
    template <class Tan>
    typename Tan::Coeffs history_coeffs(double ri, double rj, double mi, double mj,
                                        bool wall) const {
        return Tan::history_coeffs(*this, shape(ri, rj, mi, mj, wall));
    }
    template <class Tan>
    typename Tan::Coeffs history_coeffs_plane(double ri, double mi) const {
        return Tan::history_coeffs(*this, plane_shape(ri, mi));
    }
    /// Cundall-Strack's spring constants (tests, diagnostics).
    SpringCoeffs spring(double ri, double rj, double mi, double mj, bool wall) const {
        return history_coeffs<CundallStrack>(ri, rj, mi, mj, wall);
    }
    SpringCoeffs spring_plane(double ri, double mi) const {
        return history_coeffs_plane<CundallStrack>(ri, mi);
    }
};

} // namespace gs::engine::contact
