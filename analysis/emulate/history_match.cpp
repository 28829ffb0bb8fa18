// History matching in waves (history_match.hpp).
#include "analysis/emulate/history_match.hpp"

#include <gsl/gsl_qrng.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/core/errors.hpp"

namespace gs::analysis {

std::vector<std::vector<double>> sobol_points(const std::vector<CalibrationFactor>& factors,
                                              int count, std::uint64_t seed) {
    const auto d = static_cast<unsigned>(factors.size());
    if (d == 0 || d > 40) throw InputError("calibration: 1 to 40 factors are supported");
    gsl_qrng* q = gsl_qrng_alloc(gsl_qrng_sobol, d);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> shift(d);
    for (double& s : shift)
        s = u(rng);
    std::vector<std::vector<double>> out(static_cast<std::size_t>(std::max(count, 0)),
                                         std::vector<double>(d));
    std::vector<double> v(d);
    for (auto& p : out) {
        gsl_qrng_get(q, v.data());
        for (unsigned j = 0; j < d; ++j) {
            double t = v[j] + shift[j];
            t -= std::floor(t);
            const CalibrationFactor& f = factors[j];
            p[j] = f.integer ? std::min(f.hi, f.lo + std::floor(t * (f.hi - f.lo + 1)))
                             : f.lo + t * (f.hi - f.lo);
        }
    }
    gsl_qrng_free(q);
    return out;
}

namespace {

double scaled_d2(const std::vector<double>& a, const std::vector<double>& b,
                 const std::vector<CalibrationFactor>& f) {
    double s = 0;
    for (std::size_t j = 0; j < a.size(); ++j) {
        const double t = (a[j] - b[j]) / (f[j].hi - f[j].lo);
        s += t * t;
    }
    return s;
}

} // namespace

std::vector<std::vector<double>> maximin_subset(const std::vector<std::vector<double>>& points,
                                                const std::vector<std::vector<double>>& existing,
                                                const std::vector<CalibrationFactor>& factors,
                                                int count) {
    std::vector<std::vector<double>> chosen;
    if (points.empty() || count <= 0) return chosen;
    std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < points.size(); ++i)
        for (const auto& e : existing)
            nearest[i] = std::min(nearest[i], scaled_d2(points[i], e, factors));
    std::vector<bool> taken(points.size(), false);
    for (int k = 0; k < count && k < static_cast<int>(points.size()); ++k) {
        // With nothing placed yet every distance is infinite: the first point is taken.
        std::size_t best = points.size();
        double best_d = -1;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (!taken[i] && nearest[i] > best_d) {
                best_d = nearest[i];
                best = i;
            }
        if (best == points.size()) break;
        taken[best] = true;
        chosen.push_back(points[best]);
        for (std::size_t i = 0; i < points.size(); ++i)
            nearest[i] = std::min(nearest[i], scaled_d2(points[i], points[best], factors));
    }
    return chosen;
}

CrossingTerms crossing_implausibility(const Emulator& em, const std::vector<double>& x,
                                      const CalibrationTarget& t) {
    std::vector<double> xg = x;
    xg.push_back(t.ln_gamma);
    const Prediction p = em.predict(xg);
    const double h = kCrossingSlopeStep;
    xg.back() = t.ln_gamma + h;
    const double up = em.predict(xg).mean;
    xg.back() = t.ln_gamma - h;
    const double down = em.predict(xg).mean;
    CrossingTerms out;
    out.mean = p.mean;
    out.var = p.var;
    out.slope = (up - down) / (2 * h);
    const double s = out.slope * t.ln_sd;
    out.implausibility = std::abs(p.mean - t.value) / std::sqrt(p.var + s * s + t.discrepancy_var);
    return out;
}

std::vector<std::vector<double>> nroy_candidates(const std::vector<CalibrationFactor>& factors,
                                                 const HistoryMatchSpec& spec, int wave,
                                                 int level) {
    const std::uint64_t wave_seed = spec.seed * 1000003ULL + static_cast<std::uint64_t>(wave);
    return sobol_points(factors, spec.candidates,
                        wave_seed + 104729ULL * (static_cast<std::uint64_t>(level) + 1) + 17);
}

std::vector<double> HistoryMatch::target_implausibility(int level, const std::vector<double>& x,
                                                        int upto) const {
    std::vector<double> out(targets.size(), std::numeric_limits<double>::quiet_NaN());
    const std::size_t last =
        upto <= 0 ? emulators.size() : std::min(emulators.size(), static_cast<std::size_t>(upto));
    for (std::size_t w = 0; w < last; ++w) {
        const auto& per_target = emulators[w].em[static_cast<std::size_t>(level)];
        for (std::size_t t = 0; t < per_target.size() && t < out.size(); ++t) {
            if (!per_target[t]) continue;
            const CalibrationTarget& tg = targets[t];
            double I = 0;
            if (tg.crossing) {
                I = crossing_implausibility(*per_target[t], x, tg).implausibility;
            } else {
                const Prediction p = per_target[t]->predict(x);
                I = std::abs(tg.value - p.mean) /
                    std::sqrt(p.var + tg.obs_var + tg.discrepancy_var);
            }
            out[t] = std::isnan(out[t]) ? I : std::max(out[t], I);
        }
    }
    return out;
}

std::optional<Prediction> HistoryMatch::target_prediction(int level, const std::vector<double>& x,
                                                          std::size_t t, int upto) const {
    const std::size_t last =
        upto <= 0 ? emulators.size() : std::min(emulators.size(), static_cast<std::size_t>(upto));
    for (std::size_t w = last; w-- > 0;) {
        const auto& per_target = emulators[w].em[static_cast<std::size_t>(level)];
        if (t >= per_target.size() || !per_target[t]) continue;
        if (!targets[t].crossing) return per_target[t]->predict(x);
        std::vector<double> xg = x;
        xg.push_back(targets[t].ln_gamma);
        return per_target[t]->predict(xg);
    }
    return std::nullopt;
}

double largest_implausibility(const std::vector<double>& per_target) {
    double worst = 0;
    for (const double I : per_target)
        if (!std::isnan(I)) worst = std::max(worst, I);
    return worst;
}

double HistoryMatch::implausibility(int level, const std::vector<double>& x, int upto) const {
    return largest_implausibility(target_implausibility(level, x, upto));
}

bool HistoryMatch::non_implausible(int level, const std::vector<double>& x, int upto) const {
    return implausibility(level, x, upto) <= cut;
}

HistoryMatch history_match(const std::vector<CalibrationFactor>& factors,
                           const std::vector<CalibrationTarget>& targets,
                           const Simulator& simulator, const HistoryMatchSpec& spec) {
    if (factors.empty()) throw InputError("calibration: no factors");
    if (targets.empty()) throw InputError("calibration: no targets");
    if (spec.levels < 1 || spec.first_wave_runs < 1 || spec.runs_per_wave < 1 ||
        spec.candidates < 1 || spec.max_waves < 1 || !(spec.cut > 0))
        throw InputError("calibration: levels, runs, candidates and waves must be positive and "
                         "the cut > 0");
    for (const CalibrationFactor& f : factors)
        if (!(f.hi > f.lo))
            throw InputError("calibration: factor '" + f.name + "' has an empty range");
    const std::vector<double>& grid = spec.ln_gamma_grid;
    for (std::size_t k = 1; k < grid.size(); ++k)
        if (!(grid[k] > grid[k - 1]))
            throw InputError("calibration: the ln gamma_n grid is not ascending");
    for (const CalibrationTarget& t : targets)
        if (t.crossing && (grid.size() < 2 || !(t.ln_gamma >= grid.front()) ||
                           !(t.ln_gamma <= grid.back()) || !(t.ln_sd > 0)))
            throw InputError("calibration: the crossing target '" + t.response +
                             "' needs ln_sd > 0 and a grid of at least two ln gamma_n around its "
                             "ln gamma_n");
    HistoryMatch hm;
    hm.targets = targets;
    hm.cut = spec.cut;
    const auto L = static_cast<std::size_t>(spec.levels);
    const std::size_t T = targets.size();
    std::vector<bool> alive(L, true);
    double previous_fraction = 1.0;
    for (int wave = 1; wave <= spec.max_waves; ++wave) {
        WaveReport rep;
        rep.wave = wave;
        rep.level_fraction.assign(L, 0.0);
        rep.validation.assign(L, std::vector<LooDiagnostics>(T));
        rep.used.assign(L, std::vector<bool>(T, false));
        HistoryMatch::WaveEmulators we;
        we.em.assign(L, std::vector<std::shared_ptr<const Emulator>>(T));
        const std::uint64_t wave_seed = spec.seed * 1000003ULL + static_cast<std::uint64_t>(wave);
        bool any_used = false;
        for (std::size_t lv = 0; lv < L; ++lv) {
            if (!alive[lv]) continue;
            const int level = static_cast<int>(lv);
            // The design: candidates still non-implausible, spread by maximin away from the runs
            // already inside the NROY space.
            std::vector<std::vector<double>> cand = sobol_points(
                factors, spec.candidates, wave_seed + 7919ULL * static_cast<std::uint64_t>(lv));
            std::vector<std::vector<double>> keep;
            for (auto& c : cand)
                if (hm.non_implausible(level, c)) keep.push_back(std::move(c));
            std::vector<std::vector<double>> inside;
            for (const auto& r : hm.runs)
                if (r.level == level && r.out.ok && hm.non_implausible(level, r.x))
                    inside.push_back(r.x);
            const int n_new = wave == 1 ? spec.first_wave_runs : spec.runs_per_wave;
            const auto design = maximin_subset(keep, inside, factors, n_new);
            const std::vector<SimulatorOutput> outs = simulator(level, design);
            if (outs.size() != design.size())
                throw InputError("calibration: the simulator returned " +
                                 std::to_string(outs.size()) + " outputs for " +
                                 std::to_string(design.size()) + " points");
            for (std::size_t i = 0; i < design.size(); ++i) {
                if (outs[i].ok && (outs[i].mean.size() != T || outs[i].var.size() != T))
                    throw InputError("calibration: the simulator returned " +
                                     std::to_string(outs[i].mean.size()) + " responses for " +
                                     std::to_string(T) + " targets");
                for (std::size_t t = 0; t < T && outs[i].ok; ++t)
                    if (targets[t].crossing &&
                        (outs[i].curve_mean.size() != T || outs[i].curve_var.size() != T ||
                         outs[i].curve_mean[t].size() != grid.size() ||
                         outs[i].curve_var[t].size() != grid.size()))
                        throw InputError("calibration: the simulator returned no response on "
                                         "the ln gamma_n grid for the crossing target '" +
                                         targets[t].response + "'");
                hm.runs.push_back({wave, level, design[i], outs[i]});
                ++rep.runs;
                rep.failed_runs += !outs[i].ok;
            }
            // This wave's emulators: trained on every successful run of the level that lies in
            // the NROY space of the previous waves (the space they will be asked about).
            // Too few of them for an emulator (a small wave in a small NROY space: fewer than
            // the factors + 3 an emulator needs): every successful run of the level instead, the
            // leave-one-out test judging whether that emulator can speak for the NROY space.
            TrainingSet base;
            std::vector<const HistoryMatch::Run*> train;
            for (const auto& r : hm.runs)
                if (r.level == level && r.out.ok && hm.non_implausible(level, r.x))
                    train.push_back(&r);
            if (train.size() < factors.size() + 3) {
                train.clear();
                for (const auto& r : hm.runs)
                    if (r.level == level && r.out.ok) train.push_back(&r);
            }
            std::vector<double> lo, hi;
            for (const CalibrationFactor& f : factors) {
                lo.push_back(f.lo);
                hi.push_back(f.hi);
            }
            for (std::size_t t = 0; t < T; ++t) {
                // The points measured for this target: a point whose runs failed at some gamma_n
                // (a NaN entry) trains on the entries it has.
                std::size_t measured = 0;
                for (const auto* r : train) {
                    bool any = false;
                    if (targets[t].crossing) {
                        for (double y : r->out.curve_mean[t])
                            any = any || std::isfinite(y);
                    } else {
                        any = std::isfinite(r->out.mean[t]);
                    }
                    measured += any;
                }
                if (measured < factors.size() + 3) {
                    rep.validation[lv][t].verdict =
                        "not fitted: " + std::to_string(measured) + " runs inside the space";
                    continue;
                }
                TrainingSet ts;
                std::vector<double> tlo = lo, thi = hi;
                if (targets[t].crossing) {
                    // Inputs (factors, ln gamma_n): each run's responses on the grid, one
                    // leave-one-out group per run (its factor point).
                    tlo.push_back(grid.front());
                    thi.push_back(grid.back());
                    for (std::size_t i = 0; i < train.size(); ++i)
                        for (std::size_t k = 0; k < grid.size(); ++k) {
                            if (!std::isfinite(train[i]->out.curve_mean[t][k])) continue;
                            std::vector<double> xg = train[i]->x;
                            xg.push_back(grid[k]);
                            ts.x.push_back(std::move(xg));
                            ts.y.push_back(train[i]->out.curve_mean[t][k]);
                            ts.noise_var.push_back(train[i]->out.curve_var[t][k]);
                            ts.group.push_back(static_cast<int>(i));
                        }
                } else {
                    for (const auto* r : train) {
                        if (!std::isfinite(r->out.mean[t])) continue;
                        ts.x.push_back(r->x);
                        ts.y.push_back(r->out.mean[t]);
                        ts.noise_var.push_back(r->out.var[t]);
                    }
                }
                auto em = std::make_shared<Emulator>(Emulator::fit(ts, tlo, thi, spec.emulator));
                rep.validation[lv][t] = em->leave_one_out();
                if (rep.validation[lv][t].passed) {
                    we.em[lv][t] = em;
                    rep.used[lv][t] = true;
                    any_used = true;
                }
            }
        }
        hm.emulators.push_back(std::move(we));
        hm.waves.push_back(std::move(rep));
        WaveReport& r = hm.waves.back();
        // The NROY share after the cut, on fresh candidates over each level's whole box.
        double total = 0;
        for (std::size_t lv = 0; lv < L; ++lv) {
            if (!alive[lv]) continue;
            const auto cand = nroy_candidates(factors, spec, wave, static_cast<int>(lv));
            int pass = 0;
            for (const auto& c : cand)
                pass += hm.non_implausible(static_cast<int>(lv), c);
            r.level_fraction[lv] = static_cast<double>(pass) / spec.candidates;
            if (pass == 0) alive[lv] = false;
            total += r.level_fraction[lv];
        }
        r.fraction = total / static_cast<double>(L);
        if (r.fraction == 0)
            r.stop = "empty: no candidate of any level is non-implausible";
        else if (!any_used)
            r.stop = "no emulator passed its validation: the space cannot be cut further";
        else if (wave > 1 && r.fraction > spec.min_shrink * previous_fraction)
            r.stop = "stopped shrinking: the wave kept " +
                     std::to_string(r.fraction / previous_fraction) + " of the space (more than " +
                     std::to_string(spec.min_shrink) + ")";
        else if (wave == spec.max_waves)
            r.stop = "the last wave (" + std::to_string(spec.max_waves) + ")";
        previous_fraction = r.fraction;
        if (!r.stop.empty()) break;
    }
    return hm;
}

} // namespace gs::analysis
