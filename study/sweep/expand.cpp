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
#include "study/sweep/hash.hpp"

namespace gs::study {

std::vector<std::string> Sweep::keys() const {
    std::vector<std::string> out;
    for (const AxisGroup& g : groups)
        for (const Axis& a : g.axes)
            out.push_back(a.key);
    return out;
}

std::size_t Sweep::points() const {
    std::size_t n = 1;
    for (const AxisGroup& g : groups)
        n *= g.size();
    return n;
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

std::vector<RunSpec> expand(const Sweep& sw) {
    std::vector<RunSpec> runs;
    const std::vector<std::string> keys = sw.keys();
    const std::size_t points = sw.points();
    runs.reserve(points * static_cast<std::size_t>(sw.replicas));
    std::map<std::string, std::size_t> ids;
    std::vector<std::vector<const AxisValue*>> raw;   // per point: the values as written
    std::vector<std::size_t> at(sw.groups.size(), 0); // odometer, last group fastest
    for (std::size_t p = 0; p < points; ++p) {
        std::size_t rest = p;
        for (std::size_t g = sw.groups.size(); g-- > 0;) {
            at[g] = rest % sw.groups[g].size();
            rest /= sw.groups[g].size();
        }
        // The scene of this point: the base text loaded afresh (so errors keep their lines), with
        // each axis's value set.
        YAML::Node root = text::load_yaml(sw.scene_text, sw.scene_file);
        root["seed"] = "0";
        std::vector<std::pair<const Axis*, const AxisValue*>> fixed, set;
        for (const Axis& a : sw.set) {
            text::set_at_path(root, a.key, a.values.front().text, a.values.front().quoted);
            fixed.emplace_back(&a, &a.values.front());
        }
        for (std::size_t g = 0; g < sw.groups.size(); ++g)
            for (const Axis& a : sw.groups[g].axes) {
                const AxisValue& v = a.values[at[g]];
                text::set_at_path(root, a.key, v.text, v.quoted);
                set.emplace_back(&a, &a.values[at[g]]);
            }
        raw.emplace_back();
        for (const auto& [axis, value] : set)
            raw.back().push_back(value);
        engine::Scene scene;
        try {
            scene = engine::scene_from_node(root, sw.scene_file);
        } catch (const text::SourceError& e) {
            // The axis or `set` value that put the refused key there, if one did.
            const std::string msg = e.what();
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
            if (set.empty() && fixed.empty()) throw;
            if (set.empty())
                throw InputError(sw.file + ":" + std::to_string(fixed.front().first->line) +
                                 ": the values in 'set': " + msg);
            std::string point;
            for (const auto& [axis, value] : set)
                point += (point.empty() ? "" : ", ") + axis->key + "=" + value->text;
            throw InputError(sw.file + ":" + std::to_string(set.front().first->line) +
                             ": the run " + point + ": " + msg);
        }
        scene.seed = 0;
        const std::string canonical0 = engine::to_canonical_yaml(scene);
        std::vector<std::pair<std::string, std::string>> params;
        for (const std::string& k : keys)
            params.emplace_back(k, engine::canonical_value_of(scene, k));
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
            if (const auto [it, fresh] = ids.emplace(run.id, run.index); !fresh) {
                // Same resolved scene twice: name the axis whose written values differ.
                if (set.empty())
                    throw InputError(sw.file + ": two runs have the same id " + run.id);
                const std::size_t q = it->second / static_cast<std::size_t>(sw.replicas);
                std::size_t k = 0;
                while (k + 1 < set.size() && raw[q][k]->text == raw[p][k]->text)
                    ++k;
                throw InputError(sw.file + ":" + std::to_string(set[k].first->line) + ": axis '" +
                                 set[k].first->key + "': the values '" + raw[q][k]->text +
                                 "' and '" + raw[p][k]->text +
                                 "' give the same run (equal resolved scenes, id " + run.id +
                                 "); remove one of them");
            }
            runs.push_back(std::move(run));
        }
    }
    return runs;
}

} // namespace gs::study
