// Engine: the single place where the law is visited; the time loop of each law (with the
// guard's checks) is LawLoop<Law> (engine/run/law_loop.hpp), instantiated in the law units.
#include "engine/run/engine.hpp"

#include "engine/contact/registry.hpp"
#include "engine/core/box_impl.hpp"

template class gs::engine::Box<gs::engine::contact::AnyLaw>;

namespace gs::engine {

void Engine::configure(const contact::AnyLaw& law, bool gear6, bool ledger) {
    law_ = law;
    sys.nl.set_history(std::visit(
        [](const auto& l) { return contact::history_layout<std::decay_t<decltype(l)>>(); }, *law_));
    if (gear6)
        integ_.emplace<Gear6>();
    else
        integ_.emplace<Verlet>();
    ledger_ = ledger;
}

std::string Engine::law_name() const {
    return contact::law_name(*law_);
}

bool Engine::rotation() const {
    return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::needs_rotation; },
                      *law_);
}

const char* Engine::integrator_name() const {
    return std::visit([](const auto& g) { return std::decay_t<decltype(g)>::name; }, integ_);
}

void Engine::init() {
    std::visit([&](const auto& law) { LawLoop<std::decay_t<decltype(law)>>::init(sys, integ_); },
               *law_);
}

void Engine::advance(long n) {
    tripped_ = std::visit(
        [&](const auto& law) {
            return LawLoop<std::decay_t<decltype(law)>>::advance(sys, limits, integ_, ledger_, n);
        },
        *law_);
    if (tripped_)
        diagnose_trip(sys, limits, integrator_name(),
                      sys.overlap_flag ? GuardCause::overlap : GuardCause::lost);
}

void Engine::reset_ledger() {
    // Probe the rates at the current state (forces are recomputed by the next step anyway).
    std::visit([&](const auto& law) { LawLoop<std::decay_t<decltype(law)>>::probe(sys); }, *law_);
    sys.ledger = LedgerTotals{};
    sys.ledger.e0 = engine::mechanical_energy(sys);
}

std::size_t Engine::state_bytes() const {
    return sys.p.bytes() + sys.nl.bytes() +
           std::visit([](const auto& g) { return g.bytes(); }, integ_);
}

long Engine::count_contacts() const {
    long c = 0;
    const Particles& p = sys.p;
    for (const PairList* L : {&sys.nl.grain_pairs(), &sys.nl.wall_pairs()}) {
        for (std::size_t k = 0; k < L->size(); ++k) {
            const auto i = static_cast<std::size_t>(L->i[k]);
            const auto j = static_cast<std::size_t>(L->j[k]);
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
            c += dx * dx + dy * dy < L->rsum[k] * L->rsum[k];
        }
    }
    return c;
}

} // namespace gs::engine
