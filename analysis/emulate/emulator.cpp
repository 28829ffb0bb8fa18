// The Gaussian-process emulator over OpenTURNS' KrigingAlgorithm (emulator.hpp).
#include "analysis/emulate/emulator.hpp"

#include <openturns/OT.hxx>
#include <openturns/TBB.hxx>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/errors.hpp"

namespace gs::analysis {

struct Emulator::Impl {
    int d = 0;
    std::vector<double> lower, upper;
    double y_mean = 0, y_sd = 1; // standardisation of the response
    OT::Sample x_unit;           // training inputs in the unit cube
    OT::Sample y_std;            // standardised responses
    OT::Point noise_std;         // noise variances in standardised units
    std::vector<int> group;      // leave-one-out groups (empty: each point its own)
    EmulatorSpec spec;
    OT::Basis basis;
    OT::CovarianceModel covariance; // the fitted covariance (scales, amplitude)
    OT::KrigingResult result;

    OT::Point unit(const std::vector<double>& x) const {
        OT::Point u(static_cast<OT::UnsignedInteger>(d));
        for (int j = 0; j < d; ++j)
            u[static_cast<OT::UnsignedInteger>(j)] =
                (x[static_cast<std::size_t>(j)] - lower[static_cast<std::size_t>(j)]) /
                (upper[static_cast<std::size_t>(j)] - lower[static_cast<std::size_t>(j)]);
        return u;
    }
};

namespace {

// A Kriging fit on (x, y, noise): with optimise, the covariance parameters by maximum
// likelihood from the start model; without, the given model kept (leave-one-out refits).
OT::KrigingResult krige(const OT::Sample& x, const OT::Sample& y, const OT::Point& noise,
                        const OT::CovarianceModel& model, const OT::Basis& basis, bool optimise) {
    // The amplitude is fitted with the scales: OpenTURNS' closed-form amplitude estimate holds
    // only for noise-free data, and the training responses carry their sampling noise.
    OT::ResourceMap::SetAsBool("GeneralLinearModelAlgorithm-UseAnalyticalAmplitudeEstimate", false);
    // One thread: OpenTURNS shares the likelihood's and the predictions' sums among TBB threads
    // in an order that varies from call to call, so two fits of the same data differed in their
    // last bits, and a calibration's replay (which must design the next wave from the same runs
    // every time) could differ between invocations. The fits take seconds; the engine's runs
    // use the cores.
    OT::TBB::SetThreadsNumber(1);
    // OpenTURNS warns on every construction that it narrows its default scale bounds to the
    // data's extent; the bounds used are set below (and reported by scales()), so the warning
    // channel is closed and errors still reach stderr.
    OT::Log::Show(OT::Log::Flags() & ~OT::Log::WARN);
    OT::KrigingAlgorithm algo(x, y, model, basis);
    if (noise.getDimension() > 0) algo.setNoise(noise);
    algo.setOptimizeParameters(optimise);
    if (optimise) {
        // Correlation lengths between 1/50 and 10 sides of the unit cube (beyond 10 a factor is
        // inert for the emulator, below 1/50 it interpolates noise), amplitude (standardised
        // response) between 0.01 and 10: the bounds apply to the active parameters in the order
        // OpenTURNS lists them, scales first.
        const OT::Indices active = model.getActiveParameter();
        OT::Point lo(active.getSize(), 0.02), hi(active.getSize(), 10.0);
        for (OT::UnsignedInteger k = 0; k < active.getSize(); ++k)
            if (active[k] >= x.getDimension()) { // the amplitude
                lo[k] = 0.01;
                hi[k] = 10.0;
            }
        algo.setOptimizationBounds(OT::Interval(lo, hi));
    }
    algo.run();
    return algo.getResult();
}

} // namespace

Emulator::Emulator(std::unique_ptr<Impl> impl)
    : impl_(std::move(impl)) {}
Emulator::Emulator(Emulator&&) noexcept = default;
Emulator& Emulator::operator=(Emulator&&) noexcept = default;
Emulator::~Emulator() = default;

Emulator Emulator::fit(const TrainingSet& data, const std::vector<double>& lower,
                       const std::vector<double>& upper, const EmulatorSpec& spec) {
    const std::size_t n = data.x.size();
    const std::size_t d = lower.size();
    if (d == 0 || upper.size() != d)
        throw InputError("emulator: the input box needs one lower and one upper bound per input");
    for (std::size_t j = 0; j < d; ++j)
        if (!(upper[j] > lower[j]))
            throw InputError("emulator: input " + std::to_string(j) + " has an empty range [" +
                             std::to_string(lower[j]) + ", " + std::to_string(upper[j]) + "]");
    if (data.y.size() != n || (!data.noise_var.empty() && data.noise_var.size() != n) ||
        (!data.group.empty() && data.group.size() != n))
        throw InputError(
            "emulator: inputs, responses, noise variances and groups differ in length");
    if (n < d + 3)
        throw InputError("emulator: " + std::to_string(n) + " training points for " +
                         std::to_string(d) + " inputs; at least " + std::to_string(d + 3) +
                         " are needed");
    if (!data.group.empty()) {
        std::vector<int> g = data.group;
        std::sort(g.begin(), g.end());
        std::size_t largest = 0;
        for (std::size_t i = 0; i < g.size();) {
            const std::size_t j = static_cast<std::size_t>(
                std::upper_bound(g.begin() + static_cast<std::ptrdiff_t>(i), g.end(), g[i]) -
                g.begin());
            largest = std::max(largest, j - i);
            i = j;
        }
        if (n - largest < d + 2)
            throw InputError("emulator: a leave-one-out group of " + std::to_string(largest) +
                             " points leaves " + std::to_string(n - largest) + " for " +
                             std::to_string(d) + " inputs; at least " + std::to_string(d + 2) +
                             " are needed");
    }
    auto impl = std::make_unique<Impl>();
    impl->group = data.group;
    impl->d = static_cast<int>(d);
    impl->lower = lower;
    impl->upper = upper;
    impl->spec = spec;
    double mean = 0;
    for (double v : data.y) {
        if (!std::isfinite(v)) throw InputError("emulator: a training response is not finite");
        mean += v;
    }
    mean /= static_cast<double>(n);
    double var = 0;
    for (double v : data.y)
        var += (v - mean) * (v - mean);
    var /= static_cast<double>(n > 1 ? n - 1 : 1);
    impl->y_mean = mean;
    impl->y_sd = var > 0 ? std::sqrt(var) : 1.0;
    impl->x_unit = OT::Sample(n, d);
    impl->y_std = OT::Sample(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
        if (data.x[i].size() != d)
            throw InputError("emulator: training point " + std::to_string(i) + " has " +
                             std::to_string(data.x[i].size()) + " inputs, expected " +
                             std::to_string(d));
        const OT::Point u = impl->unit(data.x[i]);
        for (std::size_t j = 0; j < d; ++j)
            impl->x_unit(i, j) = u[j];
        impl->y_std(i, 0) = (data.y[i] - mean) / impl->y_sd;
    }
    if (!data.noise_var.empty()) {
        impl->noise_std = OT::Point(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (!(data.noise_var[i] >= 0))
                throw InputError("emulator: a noise variance is negative or not finite");
            // A tiny floor keeps the covariance matrix positive definite for noise-free points.
            impl->noise_std[i] = std::max(data.noise_var[i] / (impl->y_sd * impl->y_sd), 1e-10);
        }
    }
    impl->basis =
        spec.linear_trend ? OT::LinearBasisFactory(d).build() : OT::ConstantBasisFactory(d).build();
    OT::MaternModel start(OT::Point(d, 0.3), OT::Point(1, 1.0), 2.5);
    impl->result = krige(impl->x_unit, impl->y_std, impl->noise_std, OT::CovarianceModel(start),
                         impl->basis, true);
    impl->covariance = impl->result.getCovarianceModel();
    return Emulator(std::move(impl));
}

Prediction Emulator::predict(const std::vector<double>& x) const {
    if (x.size() != static_cast<std::size_t>(impl_->d))
        throw InputError("emulator: a prediction point has " + std::to_string(x.size()) +
                         " inputs, expected " + std::to_string(impl_->d));
    const OT::Point u = impl_->unit(x);
    const double m = impl_->result.getConditionalMean(u)[0];
    const double v = impl_->result.getConditionalMarginalVariance(u, 0);
    return {impl_->y_mean + impl_->y_sd * m, std::max(v, 0.0) * impl_->y_sd * impl_->y_sd};
}

std::vector<Prediction> Emulator::predict(const std::vector<std::vector<double>>& xs) const {
    std::vector<Prediction> out;
    out.reserve(xs.size());
    for (const auto& x : xs)
        out.push_back(predict(x));
    return out;
}

LooDiagnostics Emulator::leave_one_out() const {
    const Impl& m = *impl_;
    const OT::UnsignedInteger n = m.x_unit.getSize();
    LooDiagnostics out;
    out.z.assign(n, 0.0);
    out.y.assign(n, 0.0);
    out.mean.assign(n, 0.0);
    out.sd.assign(n, 0.0);
    out.noise_sd.assign(n, 0.0);
    const bool noisy = m.noise_std.getDimension() > 0;
    std::vector<bool> done(n, false);
    double se2 = 0;
    for (OT::UnsignedInteger i = 0; i < n; ++i) {
        if (done[i]) continue;
        // The point's group left out, predicted from the rest.
        OT::Indices keep;
        std::vector<OT::UnsignedInteger> left;
        for (OT::UnsignedInteger k = 0; k < n; ++k)
            if (k == i || (!m.group.empty() && m.group[k] == m.group[i]))
                left.push_back(k);
            else
                keep.add(k);
        const OT::Sample x = m.x_unit.select(keep), y = m.y_std.select(keep);
        OT::Point noise;
        if (noisy) {
            noise = OT::Point(keep.getSize());
            for (OT::UnsignedInteger k = 0; k < keep.getSize(); ++k)
                noise[k] = m.noise_std[keep[k]];
        }
        const OT::KrigingResult r = krige(x, y, noise, m.covariance, m.basis, false);
        for (const OT::UnsignedInteger p : left) {
            done[p] = true;
            const OT::Point u = m.x_unit[p];
            const double mean = r.getConditionalMean(u)[0];
            const double em_var = std::max(r.getConditionalMarginalVariance(u, 0), 0.0);
            const double nv = noisy ? m.noise_std[p] : 0.0;
            const double err = m.y_std(p, 0) - mean;
            out.z[p] = err / std::sqrt(std::max(em_var + nv, 1e-300));
            out.y[p] = m.y_mean + m.y_sd * m.y_std(p, 0);
            out.mean[p] = m.y_mean + m.y_sd * mean;
            out.sd[p] = m.y_sd * std::sqrt(em_var);
            out.noise_sd[p] = m.y_sd * std::sqrt(nv);
            se2 += err * err;
        }
    }
    const double nn = static_cast<double>(n);
    int within2 = 0, beyond3 = 0;
    double z2 = 0;
    for (double z : out.z) {
        within2 += std::abs(z) <= 2;
        beyond3 += std::abs(z) > 3;
        z2 += z * z;
    }
    out.within2 = within2 / nn;
    out.beyond3 = beyond3 / nn;
    out.mean_z2 = z2 / nn;
    out.rmse = std::sqrt(se2 / nn) * m.y_sd;
    out.passed = out.beyond3 <= m.spec.max_beyond3 && out.within2 >= m.spec.min_within2;
    out.verdict = std::string(out.passed ? "valid" : "not valid") + ": " + std::to_string(within2) +
                  " of " + std::to_string(n) + " leave-one-out errors within 2 sd (needs >= " +
                  std::to_string(static_cast<int>(std::ceil(m.spec.min_within2 * nn))) + "), " +
                  std::to_string(beyond3) + " beyond 3 sd (allowed " +
                  std::to_string(static_cast<int>(std::floor(m.spec.max_beyond3 * nn))) + ")";
    return out;
}

std::vector<double> Emulator::scales() const {
    const OT::Point s = impl_->covariance.getScale();
    return std::vector<double>(s.begin(), s.end());
}

int Emulator::dimension() const {
    return impl_->d;
}
std::size_t Emulator::size() const {
    return impl_->x_unit.getSize();
}

} // namespace gs::analysis
