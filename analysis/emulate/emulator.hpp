// Gaussian-process emulator of one continuous response (docs/calibration.md, "Emulators"):
// OpenTURNS' KrigingAlgorithm with a Matern covariance (nu = 5/2), a constant or linear trend and
// each training point's own noise variance (the response's sampling variance: seed scatter and
// block errors are measured, not fitted), its hyperparameters by maximum likelihood. Inputs are
// mapped to the unit cube of the given box and the response standardised before fitting, so
// the optimiser's bounds mean the same for every factor and response. The emulator's
// leave-one-out validation (the covariance parameters kept, each point predicted from the
// others) gives the standardised errors that decide whether it may be used to rule out space.
// OpenTURNS stays behind this interface: its headers are included only in emulator.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace gs::analysis {

/// The training data: n points of d inputs, the response and its noise variance per point.
struct TrainingSet {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    std::vector<double> noise_var; // >= 0, same units as y^2 (empty: no noise)
    /// Leave-one-out groups (empty: each point its own): points with the same group are left out
    /// together, e.g. one factor point's responses at several gamma_n, so that the validation
    /// predicts a point of the factor space from the others, not from its own neighbours.
    std::vector<int> group;
};

struct EmulatorSpec {
    bool linear_trend = true; // trend: linear in the inputs (else constant)
    /// Leave-one-out acceptance (Bastos & O'Hagan 2009 diagnostics for Gaussian errors): at most
    /// this share of standardised errors beyond 3 (Gaussian: 0.27 %) ...
    double max_beyond3 = 0.05;
    /// ... and the share within 2 (Gaussian: 95.4 %) at least this.
    double min_within2 = 0.80;
};

/// The emulator's prediction of the mean response (var: its variance, without the noise).
struct Prediction {
    double mean = 0;
    double var = 0;
};

struct LooDiagnostics {
    std::vector<double> z; // (y_i - mean_-i) / sqrt(var_-i + noise_i)
    /// Per training point, response units: the value, the mean and sd predicted without its
    /// group (the emulator's sd, without the noise), and the point's noise sd.
    std::vector<double> y, mean, sd, noise_sd;
    double within2 = 0; // share with |z| <= 2
    double beyond3 = 0; // share with |z| > 3
    double mean_z2 = 0; // ~ 1 for a well-calibrated emulator
    double rmse = 0;    // of y_i - mean_-i, response units
    bool passed = false;
    std::string verdict; // why it passed or failed, in words
};

class Emulator {
  public:
    /// Fits on the set; lower, upper: the input box (the unit cube's corners). Throws
    /// gs::InputError for fewer than d + 3 points, mismatched sizes, an empty box side or a
    /// leave-one-out group so large that fewer than d + 2 points remain without it.
    static Emulator fit(const TrainingSet& data, const std::vector<double>& lower,
                        const std::vector<double>& upper, const EmulatorSpec& spec = {});

    Prediction predict(const std::vector<double>& x) const;
    std::vector<Prediction> predict(const std::vector<std::vector<double>>& xs) const;

    /// Leave-one-out standardised errors and the verdict of spec's acceptance rule.
    LooDiagnostics leave_one_out() const;

    /// Correlation lengths in unit-cube coordinates (one per input), for the report.
    std::vector<double> scales() const;

    int dimension() const;
    std::size_t size() const;

    Emulator(Emulator&&) noexcept;
    Emulator& operator=(Emulator&&) noexcept;
    ~Emulator();

  private:
    struct Impl;
    explicit Emulator(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace gs::analysis
