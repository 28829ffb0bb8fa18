// Reading a run file for export and pictures (see run_view.hpp).
#include "analysis/view/run_view.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"

namespace gs::analysis {

namespace L = engine::layout;
using engine::io::RunFileReader;

namespace {

std::string dims_text(const std::vector<std::size_t>& d) {
    std::string s = "[";
    for (std::size_t i = 0; i < d.size(); ++i)
        s.append(i ? " " : "").append(std::to_string(d[i]));
    return s + "]";
}

/// Reads a numeric dataset whose shape must be `want` (0 in want: any extent).
std::vector<double> read_shaped(const RunFileReader& r, const std::string& path,
                                const std::vector<std::size_t>& want) {
    if (!r.has(path)) throw InputError(r.path() + ": no dataset '" + path + "'");
    std::vector<std::size_t> d;
    std::vector<double> v = r.read_doubles(path, &d);
    bool ok = d.size() == want.size();
    for (std::size_t k = 0; ok && k < d.size(); ++k)
        ok = want[k] == 0 || d[k] == want[k];
    if (!ok) {
        std::string w = "[";
        for (std::size_t k = 0; k < want.size(); ++k)
            w.append(k ? " " : "").append(want[k] ? std::to_string(want[k]) : std::string("*"));
        throw InputError(r.path() + ": dataset '" + path + "' has shape " + dims_text(d) +
                         ", expected " + w + "]");
    }
    return v;
}

std::vector<std::size_t> shape_of(const RunFileReader& r, const std::string& path) {
    return r.info(path).dims;
}

std::vector<double> slice(const std::vector<double>& v, std::size_t k, std::size_t per) {
    return {v.begin() + static_cast<std::ptrdiff_t>(k * per),
            v.begin() + static_cast<std::ptrdiff_t>((k + 1) * per)};
}

RunView load(const std::string& path, const FrameChoice& choice, bool with_field) {
    const RunFileReader r(path);
    RunView view;
    view.path = path;
    if (!r.has(L::kGrainRadius))
        throw InputError(path + ": not a run file of a shaken scene (no " +
                         std::string(L::kGrainRadius) + ")");
    view.radius = read_shaped(r, L::kGrainRadius, {0});
    const std::size_t n = view.radius.size();
    if (n == 0) throw InputError(path + ": the run file holds no grains");
    view.grains = n;
    view.mass =
        r.has(L::kGrainMass) ? read_shaped(r, L::kGrainMass, {n}) : std::vector<double>(n, 0.0);
    if (r.has(L::kWallX0)) {
        view.wx = read_shaped(r, L::kWallX0, {0});
        view.wy = read_shaped(r, L::kWallY, {view.wx.size()});
        view.wr = read_shaped(r, L::kWallRadius, {view.wx.size()});
    }
    if (r.has_attr(L::kParameters, "width")) view.width = r.attr_double(L::kParameters, "width");
    if (r.has(L::kFramePositions)) {
        const std::vector<std::size_t> d = shape_of(r, L::kFramePositions);
        view.recorded_frames = d.empty() ? 0 : d[0];
    }
    const bool recorded = view.recorded_frames > 0;

    if (choice.kind == FrameChoice::Kind::final_state) {
        ViewFrame f;
        f.xy = read_shaped(r, L::kFinalPosition, {n, 2});
        f.v = read_shaped(r, L::kFinalVelocity, {n, 2});
        if (r.has(L::kFinalOmega)) f.omega = read_shaped(r, L::kFinalOmega, {n});
        if (r.has_attr(L::kGrainsFinal, "time")) f.time = r.attr_double(L::kGrainsFinal, "time");
        if (r.has_attr(L::kProvenance, L::kSteps)) f.step = r.attr_int(L::kProvenance, L::kSteps);
        view.frames.push_back(std::move(f));
        view.final_state = true;
    } else {
        if (!recorded)
            throw InputError(path + ": the run has no particle frames (the scene key " +
                             std::string(kFramesKey) +
                             " records one every N cycles; it is 0 = none here); --final uses "
                             "the final state instead");
        const std::vector<double> xy = read_shaped(r, L::kFramePositions, {0, n, 2});
        const std::size_t frames = xy.size() / (2 * n);
        const std::vector<double> t = read_shaped(r, L::kFrameTimes, {frames});
        std::vector<double> steps;
        if (r.has(L::kFrameSteps)) steps = read_shaped(r, L::kFrameSteps, {frames});
        const std::vector<double> v = r.has(L::kFrameVelocities)
                                          ? read_shaped(r, L::kFrameVelocities, {frames, n, 2})
                                          : std::vector<double>(frames * n * 2, 0.0);
        std::vector<double> w;
        if (r.has(L::kFrameOmegas)) w = read_shaped(r, L::kFrameOmegas, {frames, n});
        std::size_t first = 0, last = frames; // [first, last)
        if (choice.kind == FrameChoice::Kind::one) {
            const long k =
                choice.index < 0 ? static_cast<long>(frames) + choice.index : choice.index;
            if (k < 0 || k >= static_cast<long>(frames))
                throw InputError(
                    path + ": frame " + std::to_string(choice.index) +
                    " does not exist (the run has " + std::to_string(frames) +
                    (frames == 1 ? " frame: 0" : " frames: 0 to " + std::to_string(frames - 1)) +
                    ", or -" + std::to_string(frames) + " to -1 from the end)");
            first = static_cast<std::size_t>(k);
            last = first + 1;
        }
        for (std::size_t k = first; k < last; ++k) {
            ViewFrame f;
            f.time = t[k];
            f.index = static_cast<long>(k);
            // A step outside the int64 range (a damaged file) is as unknown as a missing one.
            f.step = steps.empty() || !(std::abs(steps[k]) < 9.2e18)
                         ? -1
                         : static_cast<std::int64_t>(steps[k]);
            f.xy = slice(xy, k, 2 * n);
            f.v = slice(v, k, 2 * n);
            if (!w.empty()) f.omega = slice(w, k, n);
            view.frames.push_back(std::move(f));
        }
    }

    if (with_field) {
        const std::string ux = L::member(L::kDisplacement, L::kFieldUx);
        if (!r.has(ux))
            throw InputError(path + ": no averaged field (" + std::string(L::kDisplacement) + ")");
        const std::vector<std::size_t> d = shape_of(r, ux);
        if (d.size() != 2)
            throw InputError(path + ": dataset '" + ux + "' has shape " + dims_text(d) +
                             ", expected [ny nx]");
        view.ny = d[0];
        view.nx = d[1];
        view.ux = read_shaped(r, ux, {view.ny, view.nx});
        view.uy = read_shaped(r, L::member(L::kDisplacement, L::kFieldUy), {view.ny, view.nx});
        view.cell = r.attr_double(L::kDisplacement, L::kFieldCellSize);
        if (!(view.cell > 0) || !std::isfinite(view.cell))
            throw InputError(path + ": " + std::string(L::kDisplacement) + "@" + L::kFieldCellSize +
                             " is not a positive number");
    }
    return view;
}

} // namespace

RunView load_run_view(const std::string& path, const FrameChoice& choice, bool with_field) {
    try {
        return load(path, choice, with_field);
    } catch (const InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        // The reader's own failures (a dataset of another type, an unreadable object) are the
        // file's fault, not the program's: an input error like the others.
        throw InputError(e.what());
    }
}

} // namespace gs::analysis
