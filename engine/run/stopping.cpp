// Sequential stopping of the averaging (stopping.hpp).
#include "engine/run/stopping.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gs::engine {

double sign_threshold(double alpha, int looks, int dof) {
    return gsl_cdf_tdist_Qinv(alpha / (2.0 * looks), static_cast<double>(dof));
}

AveragingStop::AveragingStop(const Scene& s, const DisplacementField& f) {
    const StopSpec& st = s.schedule.stop;
    rule_ = st.rule;
    if (rule_ == StopRule::none) return;
    target_se_ = st.se;
    alpha_ = st.alpha;
    ux_ = st.component == StopComponent::ux;
    block_cycles_ = s.output.block_cycles;
    // Looks at block ends: the first at or after min_cycles (and with at least two blocks), the
    // last at the last whole block of averaged_cycles.
    min_blocks_ = std::max(2, (st.min_cycles + block_cycles_ - 1) / block_cycles_);
    max_blocks_ = s.schedule.averaged_cycles / block_cycles_;
    const double w = s.container.width;
    for (int iy = 0; iy < f.ny(); ++iy) {
        const double yc = (iy + 0.5) * f.cell();
        if (yc < st.y_min || yc > st.y_max) continue;
        for (int ix = 0; ix < f.nx(); ++ix) {
            const double xc = (ix + 0.5) * f.cell();
            if (xc >= st.x_min && xc <= st.x_max) {
                cells_.push_back(iy * f.nx() + ix);
                signs_.push_back(1.0);
            } else if (w - xc >= st.x_min && w - xc <= st.x_max) {
                cells_.push_back(iy * f.nx() + ix);
                signs_.push_back(ux_ ? -1.0 : 1.0); // the mirror's u_x points the other way
            }
        }
    }
    set_thresholds();
}

AveragingStop::AveragingStop(StopRule rule, double target_se, double alpha, int min_blocks,
                             int max_blocks)
    : rule_(rule)
    , target_se_(target_se)
    , alpha_(alpha)
    , min_blocks_(std::max(2, min_blocks))
    , max_blocks_(max_blocks) {
    set_thresholds();
}

void AveragingStop::set_thresholds() {
    const int looks = std::max(1, max_blocks_ - min_blocks_ + 1);
    thresholds_.assign(static_cast<std::size_t>(std::max(max_blocks_, min_blocks_) + 1), 0.0);
    for (int k = 2; k < static_cast<int>(thresholds_.size()); ++k)
        thresholds_[static_cast<std::size_t>(k)] = sign_threshold(alpha_, looks, k - 1);
}

bool AveragingStop::decide(const std::vector<double>& b, std::string& why) {
    const long k = static_cast<long>(b.size());
    if (k < 2) return false;
    double m = 0;
    for (double x : b)
        m += x;
    m /= static_cast<double>(k);
    double ss = 0;
    for (double x : b)
        ss += (x - m) * (x - m);
    const double se = std::sqrt(ss / static_cast<double>(k - 1) / static_cast<double>(k));
    mean_ = m;
    se_ = se;
    if (k < min_blocks_ || !std::isfinite(m) || !std::isfinite(se)) return false;
    char buf[240];
    if (rule_ == StopRule::se) {
        if (!(se < target_se_)) return false;
        std::snprintf(buf, sizeof buf,
                      "se: standard error %.4g < %.4g after %ld blocks (mean %.4g)", se, target_se_,
                      k, m);
        why = buf;
        return true;
    }
    const double t = k < static_cast<long>(thresholds_.size())
                         ? thresholds_[static_cast<std::size_t>(k)]
                         : sign_threshold(alpha_, std::max(1, max_blocks_ - min_blocks_ + 1),
                                          static_cast<int>(k - 1));
    if (!(se > 0) || !(std::abs(m) > t * se)) return false;
    std::snprintf(buf, sizeof buf,
                  "sign: |mean| / se = %.4g > %.4g (t, %ld dof, alpha %.3g over %d looks) after "
                  "%ld blocks: mean %.4g, se %.4g",
                  std::abs(m) / se, t, k - 1, alpha_, std::max(1, max_blocks_ - min_blocks_ + 1), k,
                  m, se);
    why = buf;
    return true;
}

bool AveragingStop::after_cycle(const DisplacementField& f, long cycles) {
    if (rule_ == StopRule::none || cycles % block_cycles_ != 0) return false;
    const DisplacementField::Result r = f.result();
    const std::vector<double>& u = ux_ ? r.ux : r.uy;
    double sum = 0, n = 0;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
        const auto c = static_cast<std::size_t>(cells_[i]);
        if (r.samples[c] > 0 && std::isfinite(u[c])) {
            sum += signs_[i] * u[c] * r.samples[c];
            n += r.samples[c];
        }
    }
    const double dn = n - n_prev_;
    blocks_.push_back(dn > 0 ? (sum - sum_prev_) / dn : std::nan(""));
    sum_prev_ = sum;
    n_prev_ = n;
    std::string why;
    if (decide(blocks_, why)) {
        reason_ = why;
        return true;
    }
    return false;
}

} // namespace gs::engine
