// Neighbour search: a bounded cell grid in the container frame plus an overflow list for grains
// above it, feeding Verlet pair lists with a skin (ARCHITECTURE.md, "One time step"). Wall-wall
// pairs are never listed. Grain-grain and grain-wall pairs are kept apart so the kernel for wall
// pairs skips the writes and spin loads of the kinematic partner.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "engine/contact/pair_coeffs.hpp"
#include "engine/core/particles.hpp"
#include "engine/neighbor/contact_history.hpp"

namespace gs::engine {

/// The recipe of the cached constants (the parts' own recipes, engine/contact/recipe.hpp; only
/// declared here: the units that compute constants, engine/neighbor/coeffs.cpp among them,
/// include it).
using contact::CoeffRecipe;

/// Candidate pairs (i, j) with i a grain; per-pair constants cached at build time.
struct PairList {
    std::vector<Index> i, j;
    std::vector<double> rsum; // R_i + R_j
    std::vector<contact::PairCoeffs> c;
    void clear() {
        i.clear();
        j.clear();
        rsum.clear();
        c.clear();
    }
    std::size_t size() const { return i.size(); }
    std::size_t bytes() const { return capacity_bytes(i, j, rsum, c); }
    void push(Index a, Index b, double rs, const contact::PairCoeffs& k) {
        i.push_back(a);
        j.push_back(b);
        rsum.push_back(rs);
        c.push_back(k);
    }
};

/// Grains that may touch a flat backing wall (sign: +1 left wall, normal +x; -1 right wall) or
/// the flat floor.
struct PlaneList {
    std::vector<Index> i;
    std::vector<contact::PairCoeffs> c;
    void clear() {
        i.clear();
        c.clear();
    }
};

/// Geometry of the flat walls that continue the side walls upward (container frame): the
/// half-lines {x = x_left, y >= y_start_left} and {x = x_right, y >= y_start_right}.
/// `floor`: a flat bottom, the line y = y_floor (container.bottom: flat), independent of
/// `enabled`.
struct FlatWalls {
    bool enabled = false;
    double x_left = 0, x_right = 0;
    double y_start_left = 0, y_start_right = 0; // tops of the highest wall particles
    bool floor = false;
    double y_floor = 0;
    /// Distance from a container-frame point to a half-line (side: 0 left, 1 right) or, side 2,
    /// the signed height above the floor.
    double distance(int side, double xc, double y) const;
};

/// Cell grid + Verlet lists. Memory is reserved once; rebuilds do not allocate once the lists
/// have reached their working size.
class NeighborList {
  public:
    struct Geometry {
        double x_lo, x_hi; // container-frame extent of the grid
        double y_lo, y_hi; // grains with y >= y_hi go to the overflow list
        double cell;       // >= largest cutoff R_i + R_j + skin
    };

    void setup(const Geometry& g, double skin, const CoeffRecipe& recipe, const FlatWalls& flat);

    /// Rebuild all lists from the current state; x_box is the container displacement.
    void build(const Particles& p, double x_box);

    /// True when some grain moved more than skin/2 (container frame) since the last build, or a
    /// coordinate is not finite (so that the build's checks see it at once).
    bool needs_rebuild(const Particles& p, double x_box) const;

    /// needs_rebuild()'s test of one grain, for an integrator to run inside its own position
    /// pass (saving a pass over the grains). Valid only if `valid`.
    struct MoveCheck {
        const double* x0;
        const double* y0;
        double x_box, lim;
        bool valid;
        /// A grain now at (x, y), lab frame, built at (x0, y0), container frame: moved more than
        /// sqrt(lim) = skin/2, or not finite.
        static bool far(double x, double y, double x0, double y0, double x_box, double lim) {
            const double dx = x - x_box - x0;
            const double dy = y - y0;
            return !(dx * dx + dy * dy <= lim); // negated: NaN counts as far
        }
    };
    MoveCheck move_check(double x_box) const {
        const bool ok = builds_ > 0 && !x0_.empty();
        return {x0_.data(), y0_.data(), x_box, 0.25 * skin_ * skin_, ok};
    }
    /// The verdict of an integrator's position pass (any MoveCheck::far true), for the next
    /// rebuild_due().
    void report_moved(bool far) { verdict_ = far ? 1 : 0; }
    /// needs_rebuild(p, x_box), taken from the verdict reported since the last call if there is
    /// one (the verdict is used once), else computed.
    bool rebuild_due(const Particles& p, double x_box) {
        const int v = verdict_;
        verdict_ = -1;
        if (builds_ == 0) return true;
        return v >= 0 ? v == 1 : needs_rebuild(p, x_box);
    }

    const PairList& grain_pairs() const { return gg_; }
    const PairList& wall_pairs() const { return gw_; }
    const PlaneList& left_plane() const { return left_; }
    const PlaneList& right_plane() const { return right_; }
    const PlaneList& floor_plane() const { return floor_; }
    const FlatWalls& flat() const { return flat_; }
    const CoeffRecipe& recipe() const { return *recipe_; }
    long builds() const { return builds_; }

    /// Keep a per-contact history of the law's tangential part with this layout (its State and
    /// constants, ContactLaw::history_layout; carried across rebuilds by build()); a layout that
    /// is not `on` clears it. Switching it on marks the lists stale: build() before the next
    /// force evaluation sizes the history. Laws without history leave it off and pay nothing.
    void set_history(const contact::HistoryLayout& layout);
    ContactHistory& history() { return hist_; }
    const ContactHistory& history() const { return hist_; }
    std::size_t overflow_count() const { return over_.size(); }
    double skin() const { return skin_; }
    /// Bytes held: grid, lists, scratch, contact history.
    std::size_t bytes() const {
        return gg_.bytes() + gw_.bytes() + hist_.bytes() +
               capacity_bytes(left_.i, left_.c, right_.i, right_.c, floor_.i, floor_.c) +
               capacity_bytes(grains_.start, grains_.cell, grains_.slot, walls_.start, walls_.cell,
                              walls_.slot, next_, over_, x0_, y0_) +
               capacity_bytes(cand_gg_.i, cand_gg_.j, cand_gg_.rsum, cand_gw_.i, cand_gw_.j,
                              cand_gw_.rsum);
    }

    /// Checkpoint (engine/io/checkpoint.hpp): visits with a(name, member) all that a rebuild
    /// does not recompute from the positions alone: the lists as built (their order fixes the
    /// order of the force sums), the build positions, the contact history, the counters. The
    /// geometry and recipe come from setup(); the cell bins and candidates are scratch.
    template <class A>
    void checkpoint_state(A& a) {
        a("nl.x0", x0_);
        a("nl.y0", y0_);
        a("nl.over", over_);
        for (auto [name, L] : {std::pair{"nl.gg", &gg_}, std::pair{"nl.gw", &gw_}}) {
            const std::string n(name);
            a((n + ".i").c_str(), L->i);
            a((n + ".j").c_str(), L->j);
            a((n + ".rsum").c_str(), L->rsum);
            a((n + ".c").c_str(), L->c);
        }
        a("nl.left.i", left_.i);
        a("nl.left.c", left_.c);
        a("nl.right.i", right_.i);
        a("nl.right.c", right_.c);
        a("nl.floor.i", floor_.i);
        a("nl.floor.c", floor_.c);
        a("nl.hist.enabled", hist_.enabled);
        a("nl.hist.stale_coeffs", hist_.stale_coeffs);
        for (auto [name, H] :
             {std::pair{"nl.hist.gg", &hist_.gg}, std::pair{"nl.hist.gw", &hist_.gw},
              std::pair{"nl.hist.left", &hist_.left}, std::pair{"nl.hist.right", &hist_.right},
              std::pair{"nl.hist.floor", &hist_.floor}}) {
            const std::string n(name);
            // The part's State and constants as records of the widths it declares (the entry
            // names are those of the first history part's zeta and spring constants, which
            // checkpoints written before the history was generic hold with the same bytes).
            a.records((n + ".zeta").c_str(), H->state, H->state_width);
            a.records((n + ".c").c_str(), H->coeffs, H->coeff_width);
            a((n + ".key").c_str(), H->key);
        }
        a("nl.builds", builds_);
        a("nl.verdict", verdict_);
    }

  private:
    /// Counting sort of particles [k0, k1) by cell: slot[start[c] .. start[c + 1]) lists the
    /// particles of cell c in index order.
    struct CellBins {
        std::vector<int> start, cell;
        std::vector<Index> slot;
    };
    void bin(const Particles& p, double x_box, Index k0, Index k1, CellBins& b);
    /// Any pair (overflow region): wall-wall skipped, grain-wall as (grain, wall).
    void consider(const Particles& p, Index a, Index b);
    /// Candidate pairs of one build, written without branches: sized to an upper bound (never
    /// shrunk), the first n entries valid.
    struct Candidates {
        std::vector<Index> i, j;
        std::vector<double> rsum;
        void fit(std::size_t n) {
            if (i.size() >= n) return;
            n = std::max(n, 2 * i.size());
            i.resize(n);
            j.resize(n);
            rsum.resize(n);
        }
        void copy_to(PairList& L, std::size_t n) const {
            L.i.assign(i.begin(), i.begin() + static_cast<std::ptrdiff_t>(n));
            L.j.assign(j.begin(), j.begin() + static_cast<std::ptrdiff_t>(n));
            L.rsum.assign(rsum.begin(), rsum.begin() + static_cast<std::ptrdiff_t>(n));
        }
    };
    /// The cached constants of every pair in L (CoeffRecipe::pair) and of every grain of a plane
    /// list (CoeffRecipe::plane); in engine/neighbor/coeffs.cpp.
    void fill_coeffs(const Particles& p, PairList& L, bool wall) const;
    void fill_coeffs(const Particles& p, PlaneList& L) const;

    Geometry g_{};
    int nx_ = 0, ny_ = 0;
    double skin_ = 0;
    contact::RecipeBox recipe_;
    FlatWalls flat_;
    CellBins grains_, walls_;
    Candidates cand_gg_, cand_gw_;
    std::vector<int> next_;
    std::vector<Index> over_;
    std::vector<double> x0_, y0_; // container-frame grain positions at the last build
    PairList gg_, gw_;
    PlaneList left_, right_, floor_;
    ContactHistory hist_;
    long builds_ = 0;
    int verdict_ = -1; // -1: none reported, 0: no grain far, 1: some grain far
};

/// O(N^2) reference: every non-wall-wall pair closer than R_i + R_j + skin, as (min, max)
/// index pairs, sorted. For tests of NeighborList.
std::vector<std::pair<Index, Index>> brute_force_pairs(const Particles& p, double skin);

} // namespace gs::engine
