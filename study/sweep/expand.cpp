// A sweep's runs (sweep.hpp, expand): the product of its axis groups, each point's scene built from
// the base scene text with the `set` and axis values at their dotted keys, seeds and ids derived
// from the canonical scene text. A scene error is re-attributed to the sweep line that set its key.
#include "study/sweep/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>

#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/number.hpp"
#include "engine/text/source_error.hpp"
#include "engine/text/yaml.hpp"
#include "study/design/hash.hpp"

namespace gs::study {

std::vector<std::string> Sweep::keys() const {
    std::vector<std::string> out;
    if (!variants.empty()) out.emplace_back("variant");
    for (const AxisGroup& g : groups)
        for (const Axis& a : g.axes)
            out.push_back(a.key);
    if (sample)
        for (const design::Factor& f : sample->design.factors)
            out.push_back(f.key);
    if (calibrate) { // a calibration's runs: its factors, then the target's gamma_n
        for (const CalibrateFactor& f : calibrate->factors)
            out.push_back(f.key);
        out.emplace_back("material.gamma_n");
    }
    return out;
}

std::size_t Sweep::sample_points() const {
    if (!sample) return 1;
    return static_cast<std::size_t>(sample->design.count) *
           static_cast<std::size_t>(design::group_size(sample->design));
}

std::size_t Sweep::points() const {
    std::size_t n = variants.empty() ? 1 : variants.size();
    for (const AxisGroup& g : groups)
        n *= g.size();
    return n * sample_points();
}

std::string RunSpec::display(const std::string& canonical_value) {
    const std::optional<double> v = text::parse_number(canonical_value);
    return v ? text::format_display(*v) : canonical_value;
}

std::string RunSpec::label() const {
    std::string out;
    for (const auto& [k, v] : params)
        out += k + "=" + display(v) + " ";
    return out + "replica=" + std::to_string(replica);
}

std::uint64_t derive_seed(std::uint64_t master, int replica, const std::string& canonical_seed0) {
    return stable_hash("grainshake seed v1\nmaster: " + std::to_string(master) +
                       "\nreplica: " + std::to_string(replica) + "\n" + canonical_seed0) >>
           1;
}

std::string run_id(const std::string& canonical_scene, int model_version) {
    return hex16(stable_hash("grainshake run v1\nmodel_version: " + std::to_string(model_version) +
                             "\n" + canonical_scene));
}

Expansion expand_design(const Sweep& sw) {
    // A calibration's design is its waves' (wave 1 without runs on disk): the binary's replayer.
    if (sw.calibrate) return replay_calibration(sw, "").expansion;
    Expansion out;
    std::vector<RunSpec>& runs = out.runs;
    const std::vector<std::string> keys = sw.keys();
    const std::size_t nvar = sw.variants.empty() ? 1 : sw.variants.size();
    const std::size_t nsample = sw.sample_points();
    std::size_t grid_points = 1;
    for (const AxisGroup& g : sw.groups)
        grid_points *= g.size();
    const std::size_t points = nvar * grid_points * nsample;
    runs.reserve(points * static_cast<std::size_t>(sw.replicas));
    out.rows.reserve(points * static_cast<std::size_t>(sw.replicas));
    // The sample's points and their values (the same at every grid point and variant).
    std::vector<design::Point> spts;
    std::vector<std::vector<design::Value>> svals;
    if (sw.sample) {
        spts = design::generate(sw.sample->design, sw.seed);
        for (const design::Point& p : spts) {
            svals.emplace_back();
            for (std::size_t j = 0; j < p.u.size(); ++j)
                svals.back().push_back(design::map_unit(sw.sample->design.factors[j].dist, p.u[j]));
        }
    }
    std::map<std::string, std::size_t> ids;           // run id -> index in runs
    std::map<std::string, std::size_t> point_of_id;   // run id -> parameter point (grid/variant)
    std::vector<std::vector<const AxisValue*>> raw;   // per grid point: the values as written
    std::vector<std::size_t> at(sw.groups.size(), 0); // odometer, last group fastest
    for (std::size_t p = 0; p < points; ++p) {
        const std::size_t s_at = p % nsample;
        const std::size_t grid = (p / nsample) % grid_points;
        const std::size_t var = p / nsample / grid_points;
        std::size_t rest = grid;
        for (std::size_t g = sw.groups.size(); g-- > 0;) {
            at[g] = rest % sw.groups[g].size();
            rest /= sw.groups[g].size();
        }
        // The scene of this point: the base text loaded afresh (so errors keep their lines), with
        // the `set` values, the variant's, each axis's and each sampled factor's value set.
        YAML::Node root = text::load_yaml(sw.scene_text, sw.scene_file);
        root["seed"] = "0";
        std::vector<std::pair<const Axis*, const AxisValue*>> fixed, set;
        for (const Axis& a : sw.set) {
            text::set_at_path(root, a.key, a.values.front().text, a.values.front().quoted);
            fixed.emplace_back(&a, &a.values.front());
        }
        const Variant* variant = sw.variants.empty() ? nullptr : &sw.variants[var];
        if (variant)
            for (const Axis& a : variant->set)
                text::set_at_path(root, a.key, a.values.front().text, a.values.front().quoted);
        for (std::size_t g = 0; g < sw.groups.size(); ++g)
            for (const Axis& a : sw.groups[g].axes) {
                const AxisValue& v = a.values[at[g]];
                text::set_at_path(root, a.key, v.text, v.quoted);
                set.emplace_back(&a, &a.values[at[g]]);
            }
        // Each scene key a sampled factor sets, with the factor (index) that sets it.
        std::vector<std::pair<std::string, std::size_t>> sampled;
        if (sw.sample)
            for (std::size_t j = 0; j < svals[s_at].size(); ++j) {
                const design::Factor& f = sw.sample->design.factors[j];
                if (f.set.empty()) {
                    text::set_at_path(root, f.key, svals[s_at][j].text, false);
                    sampled.emplace_back(f.key, j);
                }
                for (const design::Coupling& c : f.set) {
                    const auto cv = design::coupled_value(c, svals[s_at][j].number);
                    if (!cv)
                        throw text::SourceError(
                            sw.file, sw.sample->factor_lines[j], f.key,
                            "sample factor '" + f.key + "' value " + svals[s_at][j].text +
                                " (sample point " + std::to_string(s_at) + "): '" + c.key +
                                "' = " + text::format_display(c.times) + " * x^" +
                                text::format_display(c.power) + " is not a finite number");
                    text::set_at_path(root, c.key, cv->text, false);
                    sampled.emplace_back(c.key, j);
                }
            }
        if (s_at == 0 && var == 0) {
            raw.emplace_back();
            for (const auto& [axis, value] : set)
                raw.back().push_back(value);
        }
        engine::Scene scene;
        try {
            scene = engine::scene_from_node(root, sw.scene_file);
        } catch (const text::SourceError& e) {
            // The axis, variant, factor or `set` value that put the refused key there, if one did.
            const std::string msg = e.what();
            for (const auto& [k, j] : sampled)
                if (e.key() == k) {
                    const std::string& name = sw.sample->design.factors[j].key;
                    throw text::SourceError(
                        sw.file, sw.sample->factor_lines[j], e.key(),
                        "sample factor '" + name + "' value '" + svals[s_at][j].text +
                            "' (sample point " + std::to_string(s_at) +
                            (k == name ? "" : ", setting '" + k + "'") + "): " + msg);
                }
            if (variant)
                for (const Axis& a : variant->set)
                    if (e.key() == a.key)
                        throw text::SourceError(sw.file, a.line, a.key,
                                                "variant '" + variant->name + "' set '" + a.key +
                                                    "' value '" + a.values.front().text +
                                                    "': " + msg);
            for (const auto& [axis, value] : fixed)
                if (e.key() == axis->key)
                    throw text::SourceError(sw.file, axis->line, axis->key,
                                            "set '" + axis->key + "' value '" + value->text +
                                                "': " + msg);
            for (const auto& [axis, value] : set)
                if (e.key() == axis->key)
                    throw text::SourceError(sw.file, axis->line, axis->key,
                                            "axis '" + axis->key + "' value '" + value->text +
                                                "': " + msg);
            if (set.empty() && fixed.empty() && !variant && !sw.sample) throw;
            std::string point;
            if (variant) point = "variant '" + variant->name + "'";
            for (const auto& [axis, value] : set)
                point += (point.empty() ? "" : ", ") + axis->key + "=" + value->text;
            if (sw.sample) {
                for (std::size_t j = 0; j < svals[s_at].size(); ++j)
                    point += (point.empty() ? "" : ", ") + sw.sample->design.factors[j].key + "=" +
                             svals[s_at][j].text;
                point += " (sample point " + std::to_string(s_at) + ")";
            }
            if (point.empty())
                throw InputError(sw.file + ":" + std::to_string(fixed.front().first->line) +
                                 ": the values in 'set': " + msg);
            const int line = !set.empty() ? set.front().first->line
                             : variant    ? variant->line
                             : sw.sample  ? sw.sample->line
                                          : fixed.front().first->line;
            throw InputError(sw.file + ":" + std::to_string(line) + ": the run " + point + ": " +
                             msg);
        }
        scene.seed = 0;
        const std::string canonical0 = engine::to_canonical_yaml(scene);
        std::vector<std::pair<std::string, std::string>> params;
        for (const std::string& k : keys) {
            const design::Factor* coupled = nullptr;
            std::size_t cj = 0;
            if (sw.sample)
                for (std::size_t j = 0; j < sw.sample->design.factors.size(); ++j)
                    if (sw.sample->design.factors[j].key == k &&
                        !sw.sample->design.factors[j].set.empty()) {
                        coupled = &sw.sample->design.factors[j];
                        cj = j;
                    }
            params.emplace_back(k, k == "variant" && variant ? variant->name
                                   : coupled                 ? svals[s_at][cj].text
                                             : engine::canonical_value_of(scene, k));
        }
        const std::size_t param_point = var * grid_points + grid;
        for (int r = 0; r < sw.replicas; ++r) {
            RunSpec run;
            run.index = runs.size();
            run.replica = r;
            run.params = params;
            run.seed = derive_seed(sw.seed, r, canonical0);
            run.scene = scene;
            run.scene.seed = run.seed;
            run.canonical = engine::to_canonical_yaml(run.scene);
            run.id = run_id(run.canonical, engine::build::model_version);
            DesignRow row;
            row.block = sw.sample ? spts[s_at].block : "";
            row.point = p;
            if (const auto [it, fresh] = ids.emplace(run.id, run.index); !fresh) {
                const std::size_t other = point_of_id[run.id];
                if (sw.sample && other == param_point) {
                    // Sample points of one grid point and variant that share a scene: one run.
                    row.run = it->second;
                    out.rows.push_back(row);
                    continue;
                }
                // Same resolved scene at two grid points or variants: name what differs.
                if (variant && other / grid_points != var)
                    throw InputError(sw.file + ":" + std::to_string(variant->line) +
                                     ": variants '" + sw.variants[other / grid_points].name +
                                     "' and '" + variant->name +
                                     "' give the same run (equal resolved scenes, id " + run.id +
                                     "); remove one of them");
                if (set.empty())
                    throw InputError(sw.file + ": two runs have the same id " + run.id);
                const std::size_t q = other % grid_points;
                std::size_t k = 0;
                while (k + 1 < set.size() && raw[q][k]->text == raw[grid][k]->text)
                    ++k;
                throw InputError(sw.file + ":" + std::to_string(set[k].first->line) + ": axis '" +
                                 set[k].first->key + "': the values '" + raw[q][k]->text +
                                 "' and '" + raw[grid][k]->text +
                                 "' give the same run (equal resolved scenes, id " + run.id +
                                 "); remove one of them");
            }
            point_of_id[run.id] = param_point;
            row.run = run.index;
            out.rows.push_back(row);
            runs.push_back(std::move(run));
        }
    }
    return out;
}

std::vector<RunSpec> expand(const Sweep& sw) {
    return expand_design(sw).runs;
}

} // namespace gs::study
