// The scene schema table (scene_schema.hpp): every key in canonical order with its accessor, the
// unit and meaning of each key, and the key table printed from them. The meaning of each key is in
// scene.hpp and docs/model.md (§1 model, §3 time step, §4 integrators).

#include "engine/scene/scene_schema.hpp"

#include "engine/contact/registry.hpp"
#include "engine/core/box_impl.hpp"
#include "engine/scene/scene_yaml.hpp"

#include "engine/text/key_path.hpp"
#include "engine/text/number.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

// The scene's box of the parts' parameters (MaterialSpec::parts, engine/contact/choices.hpp):
// instantiated here, the unit of the scene library that sees the parts' parameter types anyway.
template class gs::engine::Box<gs::engine::contact::PartParams>;

namespace gs::engine {
namespace schema {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

constexpr Range above(double lo) {
    return {lo, true, inf, false};
}
constexpr Range at_least(double lo) {
    return {lo, false, inf, false};
}
constexpr Range left_open(double lo, double hi) {
    return {lo, true, hi, false};
}
constexpr Range closed(double lo, double hi) {
    return {lo, false, hi, false};
}
constexpr Range right_open(double lo, double hi) {
    return {lo, false, hi, true};
}

constexpr Choice clamp_choices[] = {{"zero", int(ClampPolicy::zero)},
                                    {"none", int(ClampPolicy::none)}};
/// material.tangential: the spelling of each choice in contact::TangentialChoices
/// (contact::tangential_name), valued by its TangentialLaw; "none" last.
constexpr auto tangential_choices = [] {
    std::array<Choice, contact::tangential_count> c{};
    std::size_t n = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (contact::tangential_names[k] != "none") c[n++] = {contact::tangential_names[k], int(k)};
    }
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (contact::tangential_names[k] == "none") c[n++] = {contact::tangential_names[k], int(k)};
    }
    return c;
}();
/// What each material.tangential choice is, by its spelling (contact::tangential_names), with the
/// page that derives it; one line per choice of the registry (checked below), so that a choice
/// added there fails to build until it is described here.
struct ChoiceDoc {
    std::string_view name;
    std::string_view doc;
    std::string_view ref;
};
constexpr ChoiceDoc tangential_docs[] = {
    {"haff_werner", "Haff-Werner", ""},
    {"haff_werner_paper", "Haff-Werner with the paper's printed torque signs", ""},
    {"cundall_strack", "Cundall-Strack spring with a Coulomb limit", ""},
    {"haff_werner_paper_slip",
     "Haff-Werner with the printed torque signs and the slip that makes them dissipative",
     "docs/model.md §1.4c"},
    {"mindlin", "the Hertz-Mindlin spring", "docs/contact-laws.md"},
    {"none", "no tangential force", ""},
};
static_assert(
    std::size(tangential_docs) == tangential_choices.size() &&
        [] {
            for (const Choice& c : tangential_choices) {
                if (std::count_if(std::begin(tangential_docs), std::end(tangential_docs),
                                  [&](const ChoiceDoc& d) { return d.name == c.name; }) != 1)
                    return false;
            }
            return true;
        }(),
    "every material.tangential choice of the registry needs one line in tangential_docs");

/// material.tangential's meaning, its choices in their order: "tangential force law: DOC
/// (`name`), ..., or DOC (`name`)".
const char* tangential_doc() {
    static const std::string doc = [] {
        std::string s = "tangential force law: ";
        for (std::size_t i = 0; i < tangential_choices.size(); ++i) {
            const std::string_view name = tangential_choices[i].name;
            const ChoiceDoc& d =
                *std::find_if(std::begin(tangential_docs), std::end(tangential_docs),
                              [&](const ChoiceDoc& x) { return x.name == name; });
            if (i > 0) s += i + 1 == tangential_choices.size() ? ", or " : ", ";
            s.append(d.doc).append(" (`").append(name).append("`");
            if (!d.ref.empty()) s.append(", ").append(d.ref);
            s += ")";
        }
        return s;
    }();
    return doc.c_str();
}

constexpr Choice mass_choices[] = {{"sphere", int(MassModel::sphere)},
                                   {"disc", int(MassModel::disc)}};
constexpr Choice wall_meff_choices[] = {{"pair", int(WallMeff::pair)},
                                        {"grain", int(WallMeff::grain)}};
constexpr Choice bottom_choices[] = {{"particles", int(BottomKind::particles)},
                                     {"flat", int(BottomKind::flat)}};
constexpr Choice probe_choices[] = {{"none", int(ProbeKind::none)},
                                    {"collision", int(ProbeKind::collision)}};
constexpr Choice scheme_choices[] = {{"gear6", int(IntegratorKind::gear6)},
                                     {"verlet", int(IntegratorKind::verlet)}};
constexpr Choice stop_rule_choices[] = {
    {"none", int(StopRule::none)}, {"se", int(StopRule::se)}, {"sign", int(StopRule::sign)}};
constexpr Choice stop_component_choices[] = {{"uy", int(StopComponent::uy)},
                                             {"ux", int(StopComponent::ux)}};

Entry omitted_at_default(Entry e) {
    e.omit_default = true;
    return e;
}

constexpr bool required = true;
constexpr bool optional = false;

Entry map_key(std::string_view path, bool req) {
    return {.path = path, .kind = Kind::map, .required = req};
}

Entry real_key(std::string_view path, bool req, Range range, double& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::real, .required = req, .range = range, .real = ref};
}

Entry count_key(std::string_view path, bool req, Range range, int& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::count, .required = req, .range = range, .count = ref};
}

Entry text_key(std::string_view path, std::string& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::text, .text = ref};
}

Entry seed_key(std::string_view path, std::uint64_t& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::seed, .required = true, .seed = ref};
}

/// The time step: a number in `range`, or "auto" (sets dt_auto).
Entry step_key(std::string_view path, Range range, double& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::step, .required = true, .range = range, .real = ref};
}

/// A number in `range`, or "same" (empty optional: the grain-grain value applies).
Entry same_or_real_key(std::string_view path, Range range, std::optional<double>& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::same_or_real, .range = range, .maybe = ref};
}

Entry flag_key(std::string_view path, bool& (*ref)(Scene&)) {
    return {.path = path, .kind = Kind::flag, .flag = ref};
}

Entry choice_key(std::string_view path, bool req, std::span<const Choice> choices,
                 int (*get)(const Scene&), void (*set)(Scene&, int)) {
    return {.path = path,
            .kind = Kind::choice,
            .required = req,
            .choices = choices,
            .get_choice = get,
            .set_choice = set};
}

/// material.rolling: the names of contact::RollingParts, valued by their index.
constexpr auto rolling_choices = [] {
    std::array<Choice, contact::rolling_names.size()> c{};
    for (std::size_t k = 0; k < c.size(); ++k)
        c[k] = {contact::rolling_names[k], int(k)};
    return c;
}();

template <class Part, std::size_t K>
double& part_value(Scene& s) {
    return std::get<typename Part::Params>(s.material.parts.get()).*(Part::keys[K].grain);
}

template <class Part, std::size_t K>
std::optional<double>& part_wall_value(Scene& s) {
    return std::get<typename Part::Params>(s.material.parts.get()).*(Part::keys[K].wall);
}

/// The keys a part declares (Part::keys, engine/contact/part.hpp), left out at their defaults.
template <class Part, std::size_t... K>
void add_part_keys(std::vector<Entry>& e, std::index_sequence<K...>) {
    auto add = [&]<std::size_t k>(std::integral_constant<std::size_t, k>) {
        constexpr auto key = Part::keys[k];
        const Range r{key.lo, key.lo_open, inf, false};
        Entry g = omitted_at_default(real_key(key.key, optional, r, part_value<Part, k>));
        g.unit = key.unit;
        g.doc = key.doc;
        e.push_back(g);
        if constexpr (key.wall_key != nullptr) {
            Entry w =
                omitted_at_default(same_or_real_key(key.wall_key, r, part_wall_value<Part, k>));
            w.unit = key.unit;
            w.doc = key.wall_doc;
            e.push_back(w);
        }
    };
    (add(std::integral_constant<std::size_t, K>{}), ...);
}

/// material.rolling and the keys of every part that declares keys (contact::KeyedParts).
void add_part_keys(std::vector<Entry>& e) {
    e.push_back(omitted_at_default(choice_key(
        "material.rolling", optional, rolling_choices,
        [](const Scene& s) { return s.material.rolling; },
        [](Scene& s, int v) { s.material.rolling = v; })));
    [&]<class... Part>(std::tuple<Part...>*) {
        (add_part_keys<Part>(e, std::make_index_sequence<std::size(Part::keys)>{}), ...);
    }(static_cast<contact::KeyedParts*>(nullptr));
}

/// The schema in its canonical order; a map precedes its keys.
std::vector<Entry> make_entries() {
    std::vector<Entry> e;
    e.push_back(text_key("name", [](Scene& s) -> std::string& { return s.name; }));
    e.push_back(seed_key("seed", [](Scene& s) -> std::uint64_t& { return s.seed; }));

    e.push_back(map_key("container", required));
    e.push_back(real_key("container.width", required, above(0),
                         [](Scene& s) -> double& { return s.container.width; }));
    e.push_back(real_key("container.wall_height", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_height; }));
    e.push_back(map_key("container.wall_radii", optional));
    e.push_back(real_key("container.wall_radii.min", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_radii.min; }));
    e.push_back(real_key("container.wall_radii.max", required, above(0),
                         [](Scene& s) -> double& { return s.container.wall_radii.max; }));
    e.push_back(flag_key("container.flat_backing",
                         [](Scene& s) -> bool& { return s.container.flat_backing; }));
    e.push_back(
        omitted_at_default(real_key("container.wall_gap", optional, Range{},
                                    [](Scene& s) -> double& { return s.container.wall_gap; })));
    e.push_back(omitted_at_default(choice_key(
        "container.bottom", optional, bottom_choices,
        [](const Scene& s) { return int(s.container.bottom); },
        [](Scene& s, int v) { s.container.bottom = BottomKind(v); })));
    e.push_back(omitted_at_default(map_key("container.bottom_radii", optional)));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.bottom_radii.min", above(0),
        [](Scene& s) -> std::optional<double>& { return s.container.bottom_radii_min; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.bottom_radii.max", above(0),
        [](Scene& s) -> std::optional<double>& { return s.container.bottom_radii_max; })));
    e.push_back(omitted_at_default(
        same_or_real_key("container.bottom_gap", Range{}, [](Scene& s) -> std::optional<double>& {
            return s.container.bottom_gap;
        })));
    e.push_back(omitted_at_default(map_key("container.material", optional)));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.mu", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.mu; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_n", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_n; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_s", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_s; })));
    e.push_back(omitted_at_default(same_or_real_key(
        "container.material.gamma_t", at_least(0),
        [](Scene& s) -> std::optional<double>& { return s.container.material.gamma_t; })));

    e.push_back(map_key("grains", required));
    e.push_back(count_key("grains.count", required, closed(1, 1e7),
                          [](Scene& s) -> int& { return s.grains.count; }));
    e.push_back(map_key("grains.radii", required));
    e.push_back(real_key("grains.radii.min", required, above(0),
                         [](Scene& s) -> double& { return s.grains.radii.min; }));
    e.push_back(real_key("grains.radii.max", required, above(0),
                         [](Scene& s) -> double& { return s.grains.radii.max; }));
    e.push_back(real_key("grains.density", required, above(0),
                         [](Scene& s) -> double& { return s.grains.density; }));
    e.push_back(omitted_at_default(choice_key(
        "grains.mass", optional, mass_choices, [](const Scene& s) { return int(s.grains.mass); },
        [](Scene& s, int v) { s.grains.mass = MassModel(v); })));
    e.push_back(real_key("grains.inertia_factor", optional, left_open(0, 1),
                         [](Scene& s) -> double& { return s.grains.inertia_factor; }));
    e.push_back(
        omitted_at_default(real_key("grains.start_overlap", optional, Range{0, false, 1, true},
                                    [](Scene& s) -> double& { return s.grains.start_overlap; })));

    e.push_back(map_key("material", required));
    e.push_back(real_key("material.y_eff", required, above(0),
                         [](Scene& s) -> double& { return s.material.y_eff; }));
    e.push_back(real_key("material.gamma_n", required, at_least(0),
                         [](Scene& s) -> double& { return s.material.gamma_n; }));
    e.push_back(real_key("material.gamma_s", optional, at_least(0),
                         [](Scene& s) -> double& { return s.material.gamma_s; }));
    e.push_back(real_key("material.mu", optional, at_least(0),
                         [](Scene& s) -> double& { return s.material.mu; }));
    e.push_back(choice_key(
        "material.clamp", optional, clamp_choices,
        [](const Scene& s) { return int(s.material.clamp); },
        [](Scene& s, int v) { s.material.clamp = ClampPolicy(v); }));
    Entry tangential = choice_key(
        "material.tangential", optional, tangential_choices,
        [](const Scene& s) { return int(s.material.tangential); },
        [](Scene& s, int v) { s.material.tangential = TangentialLaw(v); });
    tangential.unit = "";
    tangential.doc = tangential_doc();
    e.push_back(tangential);
    e.push_back(
        omitted_at_default(real_key("material.k_t_ratio", optional, above(0),
                                    [](Scene& s) -> double& { return s.material.k_t_ratio; })));
    e.push_back(
        omitted_at_default(real_key("material.gamma_t", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.material.gamma_t; })));
    e.push_back(choice_key(
        "material.wall_meff", optional, wall_meff_choices,
        [](const Scene& s) { return int(s.material.wall_meff); },
        [](Scene& s, int v) { s.material.wall_meff = WallMeff(v); }));
    add_part_keys(e);

    e.push_back(
        real_key("gravity", optional, at_least(0), [](Scene& s) -> double& { return s.gravity; }));

    e.push_back(map_key("drive", required));
    e.push_back(real_key("drive.amplitude", required, at_least(0),
                         [](Scene& s) -> double& { return s.drive.amplitude; }));
    e.push_back(real_key("drive.frequency", required, above(0),
                         [](Scene& s) -> double& { return s.drive.frequency; }));

    e.push_back(map_key("integrator", required));
    e.push_back(choice_key(
        "integrator.scheme", required, scheme_choices,
        [](const Scene& s) { return int(s.integrator.kind); },
        [](Scene& s, int v) { s.integrator.kind = IntegratorKind(v); }));
    e.push_back(step_key("integrator.dt", left_open(0, 1e-2),
                         [](Scene& s) -> double& { return s.integrator.dt; }));
    e.push_back(real_key("integrator.dt_fraction", optional, left_open(0, 0.5),
                         [](Scene& s) -> double& { return s.integrator.dt_fraction; }));

    e.push_back(map_key("neighbor", optional));
    e.push_back(real_key("neighbor.skin", optional, above(0),
                         [](Scene& s) -> double& { return s.neighbor.skin; }));

    e.push_back(map_key("schedule", required));
    e.push_back(map_key("schedule.settle", optional));
    e.push_back(real_key("schedule.settle.gamma_n", optional, at_least(0),
                         [](Scene& s) -> double& { return s.schedule.settle.gamma_n; }));
    e.push_back(real_key("schedule.settle.v_rest", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.v_rest; }));
    e.push_back(real_key("schedule.settle.check_interval", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.check_interval; }));
    e.push_back(real_key("schedule.settle.max_time", optional, above(0),
                         [](Scene& s) -> double& { return s.schedule.settle.max_time; }));
    e.push_back(count_key("schedule.transient_cycles", required, at_least(0),
                          [](Scene& s) -> int& { return s.schedule.transient_cycles; }));
    e.push_back(count_key("schedule.averaged_cycles", required, at_least(0),
                          [](Scene& s) -> int& { return s.schedule.averaged_cycles; }));
    e.push_back(count_key("schedule.snapshots_per_cycle", optional, closed(1, 1000),
                          [](Scene& s) -> int& { return s.schedule.snapshots_per_cycle; }));
    e.push_back(omitted_at_default(
        real_key("schedule.snapshot_phase", optional, right_open(0, 1),
                 [](Scene& s) -> double& { return s.schedule.snapshot_phase; })));
    e.push_back(omitted_at_default(
        count_key("schedule.checkpoint_every", optional, at_least(0),
                  [](Scene& s) -> int& { return s.schedule.checkpoint_every; })));

    // Sequential stopping (engine/run/stopping.hpp): omitted at its defaults, so scenes
    // without it keep their canonical text, seeds and ids.
    e.push_back(omitted_at_default(map_key("schedule.stop", optional)));
    e.push_back(omitted_at_default(choice_key(
        "schedule.stop.rule", optional, stop_rule_choices,
        [](const Scene& s) { return int(s.schedule.stop.rule); },
        [](Scene& s, int v) { s.schedule.stop.rule = StopRule(v); })));
    e.push_back(omitted_at_default(choice_key(
        "schedule.stop.component", optional, stop_component_choices,
        [](const Scene& s) { return int(s.schedule.stop.component); },
        [](Scene& s, int v) { s.schedule.stop.component = StopComponent(v); })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.x_min", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.schedule.stop.x_min; })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.x_max", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.schedule.stop.x_max; })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.y_min", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.schedule.stop.y_min; })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.y_max", optional, at_least(0),
                                    [](Scene& s) -> double& { return s.schedule.stop.y_max; })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.se", optional, above(0),
                                    [](Scene& s) -> double& { return s.schedule.stop.se; })));
    e.push_back(
        omitted_at_default(real_key("schedule.stop.alpha", optional, left_open(0, 0.5),
                                    [](Scene& s) -> double& { return s.schedule.stop.alpha; })));
    e.push_back(
        omitted_at_default(count_key("schedule.stop.min_cycles", optional, at_least(0),
                                     [](Scene& s) -> int& { return s.schedule.stop.min_cycles; })));

    e.push_back(map_key("output", optional));
    e.push_back(real_key("output.field_cell", optional, above(0),
                         [](Scene& s) -> double& { return s.output.field_cell; }));
    e.push_back(real_key("output.field_height", optional, above(0),
                         [](Scene& s) -> double& { return s.output.field_height; }));
    e.push_back(count_key("output.block_cycles", optional, at_least(1),
                          [](Scene& s) -> int& { return s.output.block_cycles; }));
    e.push_back(flag_key("output.ledger", [](Scene& s) -> bool& { return s.output.ledger; }));
    e.push_back(count_key("output.snapshot_every", optional, at_least(0),
                          [](Scene& s) -> int& { return s.output.snapshot_every; }));

    e.push_back(map_key("guard", optional));
    e.push_back(real_key("guard.max_overlap_fraction", optional, left_open(0, 2),
                         [](Scene& s) -> double& { return s.guard.max_overlap_fraction; }));
    e.push_back(real_key("guard.max_height", optional, above(0),
                         [](Scene& s) -> double& { return s.guard.max_height; }));
    e.push_back(omitted_at_default(
        real_key("guard.max_ledger_residual", optional, above(0),
                 [](Scene& s) -> double& { return s.guard.max_ledger_residual; })));

    e.push_back(omitted_at_default(map_key("probe", optional)));
    e.push_back(omitted_at_default(choice_key(
        "probe.kind", optional, probe_choices, [](const Scene& s) { return int(s.probe.kind); },
        [](Scene& s, int v) { s.probe.kind = ProbeKind(v); })));
    e.push_back(omitted_at_default(
        real_key("probe.r1", optional, above(0), [](Scene& s) -> double& { return s.probe.r1; })));
    e.push_back(omitted_at_default(
        real_key("probe.r2", optional, above(0), [](Scene& s) -> double& { return s.probe.r2; })));
    e.push_back(
        omitted_at_default(flag_key("probe.wall", [](Scene& s) -> bool& { return s.probe.wall; })));
    e.push_back(omitted_at_default(real_key("probe.velocity", optional, above(0),
                                            [](Scene& s) -> double& { return s.probe.velocity; })));
    e.push_back(omitted_at_default(count_key("probe.repeat", optional, closed(1, 100000),
                                             [](Scene& s) -> int& { return s.probe.repeat; })));
    return e;
}

/// Unit and meaning of every scalar key, in schema order (checked against the entries when the
/// schema is built). Cross-key conditions that the reader checks are stated here too.
constexpr KeyDoc key_docs[] = {
    {"name", "",
     "label of the scene and name of its default output folder `results/<name>`: a plain name "
     "(no `/`, not `.` or `..`)"},
    {"seed", "", "random seed of the run"},
    {"container.width", "cm",
     "distance between the side-wall centre lines; must exceed 4 times the largest grain or wall "
     "radius"},
    {"container.wall_height", "cm",
     "height of the particle-lined part of the side walls; must stay below `guard.max_height`"},
    {"container.wall_radii.min", "cm",
     "smallest wall-particle radius (uniform distribution); at most `container.wall_radii.max`"},
    {"container.wall_radii.max", "cm", "largest wall-particle radius"},
    {"container.flat_backing", "",
     "a flat wall of the same material continues the side walls above the particle-lined part"},
    {"container.wall_gap", "cm",
     "surface gap between neighbouring wall particles, < 0 for an overlap; must lie between "
     "-`container.wall_radii.min` and `grains.radii.min`/2"},
    {"container.bottom", "",
     "the bottom between the corner particles: a row of wall particles (`particles`) or a flat "
     "floor of the same material at y = the mean wall radius (`flat`)"},
    {"container.bottom_radii.min", "cm",
     "smallest radius of the bottom row's particles (uniform distribution; the corner particles "
     "belong to the side walls); `same`: `container.wall_radii.min`; only with `container.bottom: "
     "particles`"},
    {"container.bottom_radii.max", "cm",
     "largest radius of the bottom row's particles; `same`: `container.wall_radii.max`"},
    {"container.bottom_gap", "cm",
     "surface gap between neighbouring bottom-row particles; `same`: `container.wall_gap`; must "
     "lie between minus the smallest bottom radius and `grains.radii.min`/2"},
    {"container.material.mu", "",
     "Coulomb coefficient at grain-wall contacts (wall particles and flat walls); `same`: "
     "`material.mu`"},
    {"container.material.gamma_n", "g/(cm s)",
     "normal damping at grain-wall contacts (after settling); `same`: `material.gamma_n`"},
    {"container.material.gamma_s", "1/s",
     "Haff-Werner damping at grain-wall contacts; `same`: `material.gamma_s`"},
    {"container.material.gamma_t", "1/s",
     "Cundall-Strack damping at grain-wall contacts; `same`: `material.gamma_t`"},
    {"grains.count", "", "number of mobile grains"},
    {"grains.radii.min", "cm",
     "smallest grain radius (uniform distribution); at most `grains.radii.max`"},
    {"grains.radii.max", "cm", "largest grain radius"},
    {"grains.density", "g/cm^3", "material density rho"},
    {"grains.mass", "",
     "grain mass rho 4/3 pi R^3 (`sphere`) or rho pi R^2 h (`disc`), h = (4/3) <R^3>/<R^2> so "
     "that the mean mass is the sphere model's"},
    {"grains.inertia_factor", "", "I/(m R^2): 0.4 for spheres, 0.5 for discs"},
    {"grains.start_overlap", "",
     "start with neighbours overlapping: lattice spacing (2 - f) R_max, so two R_max grains "
     "overlap by f R_max; 0: the loose lattice (spacing 2.07 R_max, no contact)"},
    {"material.y_eff", "dyn/cm^2", "Y/(1 - nu^2) of the Hertz normal force"},
    {"material.gamma_n", "g/(cm s)", "normal damping, B = gamma_n / y_eff; 0: elastic contacts"},
    {"material.gamma_s", "1/s", "Haff-Werner tangential damping"},
    {"material.mu", "", "Coulomb friction coefficient"},
    {"material.clamp", "", "attractive normal force clamped at 0 (`zero`) or kept (`none`)"},
    {"material.k_t_ratio", "",
     "Cundall-Strack: k_t / k_n,lin, k_n,lin the pair's linearised Hertz stiffness at its "
     "drive-speed impact overlap"},
    {"material.gamma_t", "1/s", "Cundall-Strack: dashpot -gamma_t m_eff g_t in the trial force"},
    {"material.wall_meff", "",
     "m_eff of the tangential term at wall contacts: the pair's, or the grain's mass"},
    {"material.rolling", "",
     "rolling-resistance part (docs/contact-laws.md): none, or a constant torque -mu_roll R_r "
     "F_n against the relative rolling (Ai et al. 2011, model A)"},
    {"gravity", "cm/s^2", "acceleration of gravity, along -y"},
    {"drive.amplitude", "cm", "A in x_box(t) = A sin(2 pi f t)"},
    {"drive.frequency", "Hz", "f in x_box(t) = A sin(2 pi f t)"},
    {"integrator.scheme", "", "Gear predictor-corrector (6 values) or velocity Verlet"},
    {"integrator.dt", "s", "time step; `auto`: from the contact time and the damping limit"},
    {"integrator.dt_fraction", "",
     "`dt: auto`: fraction of the shortest elastic Hertz contact time"},
    {"neighbor.skin", "cm",
     "Verlet-list skin; the list is rebuilt when a grain has moved skin/2 (container frame)"},
    {"schedule.settle.gamma_n", "g/(cm s)", "normal damping while the grains settle"},
    {"schedule.settle.v_rest", "cm/s",
     "settled when every grain is slower than this (checked after the free-fall time of the "
     "highest grain)"},
    {"schedule.settle.check_interval", "s", "how often rest is checked"},
    {"schedule.settle.max_time", "s", "not settled by then: the run fails"},
    {"schedule.transient_cycles", "cycles", "drive cycles before averaging"},
    {"schedule.averaged_cycles", "cycles", "drive cycles averaged"},
    {"schedule.snapshots_per_cycle", "", "field snapshots per cycle, at phases k / n"},
    {"schedule.snapshot_phase", "cycles",
     "drive phase of the snapshots: they are taken at phases phase + k / n (the first transient "
     "cycle is that much longer)"},
    {"schedule.checkpoint_every", "cycles",
     "cycles between checkpoints of the whole state beside the run file, from which a killed "
     "run resumes (docs/studies.md, Checkpoints); 0: none. Not part of the run id"},
    {"schedule.stop.rule", "",
     "sequential stopping of the averaging: none (the fixed schedule), se (the indicator's "
     "standard error below `schedule.stop.se`) or sign (its sign decided at "
     "`schedule.stop.alpha`); at most `schedule.averaged_cycles` cycles either way"},
    {"schedule.stop.component", "", "the indicator: mean u_y or u_x of the grains in the region"},
    {"schedule.stop.x_min", "cm",
     "the region's left edge (folded: the mirror region about the box centre counts too)"},
    {"schedule.stop.x_max", "cm", "the region's right edge; at most half the width"},
    {"schedule.stop.y_min", "cm", "the region's bottom"},
    {"schedule.stop.y_max", "cm", "the region's top; above `schedule.stop.y_min`"},
    {"schedule.stop.se", "cm per interval", "rule se: the target standard error"},
    {"schedule.stop.alpha", "",
     "rule sign: the probability of a decision at zero mean over all looks (Bonferroni-t)"},
    {"schedule.stop.min_cycles", "cycles",
     "averaged cycles before the first look (at least two blocks); at most "
     "`schedule.averaged_cycles`"},
    {"output.field_cell", "cm", "cell edge of the displacement field"},
    {"output.field_height", "cm", "top of the field grid (container frame)"},
    {"output.block_cycles", "cycles", "cycles per block for the standard errors"},
    {"output.ledger", "", "energy ledger, one row per cycle"},
    {"output.snapshot_every", "cycles", "cycles between particle snapshots; 0: none"},
    {"guard.max_overlap_fraction", "",
     "stop the run when an overlap exceeds this fraction of the smaller radius"},
    {"guard.max_height", "cm",
     "a grain above this height is lost; must exceed `container.wall_height`"},
    {"guard.max_ledger_residual", "",
     "with `output.ledger`: stop when the ledger's residual exceeds this fraction of the wall "
     "work at a cycle end"},
    {"probe.kind", "",
     "`collision`: the run is one head-on two-body collision (no gravity, no friction) with the "
     "scene's material, grain density and integrator, compared with the exact collision ODE; "
     "container, drive and schedule are then unused"},
    {"probe.r1", "cm", "radius of body 1"},
    {"probe.r2", "cm", "radius of body 2"},
    {"probe.wall", "", "body 2 is an immovable wall particle (m_eff = m_1)"},
    {"probe.velocity", "cm/s", "approach speed (default: the paper's 2 pi A f)"},
    {"probe.repeat", "", "timed repetitions; the cost is their median"},
};

std::string describe_range(const Range& r, std::string_view noun) {
    std::string out(noun);
    if (std::isfinite(r.lo) && std::isfinite(r.hi)) {
        out += " in ";
        out += r.lo_open ? "(" : "[";
        out += text::format_short(r.lo) + ", " + text::format_short(r.hi);
        out += r.hi_open ? ")" : "]";
    } else if (std::isfinite(r.lo)) {
        out += (r.lo_open ? " > " : " >= ") + text::format_short(r.lo);
    } else if (std::isfinite(r.hi)) {
        out += (r.hi_open ? " < " : " <= ") + text::format_short(r.hi);
    }
    return out;
}

} // namespace

const Schema& schema() {
    static const Schema instance = [] {
        Schema s;
        s.entries = make_entries();
        s.nodes.resize(s.entries.size() + 1);
        for (std::size_t i = 0; i < s.entries.size(); ++i) {
            const std::string_view path = s.entries[i].path;
            const std::size_t dot = path.rfind('.');
            const std::string_view parent =
                dot == std::string_view::npos ? "" : path.substr(0, dot);
            std::size_t parent_node = 0;
            for (std::size_t j = 0; j < i && !parent.empty(); ++j) {
                if (s.entries[j].path == parent) parent_node = j + 1;
            }
            s.nodes[i + 1].entry = &s.entries[i];
            s.nodes[i + 1].name = dot == std::string_view::npos ? path : path.substr(dot + 1);
            s.nodes[parent_node].children.push_back(i + 1);
        }
        for (const Entry& e : s.entries) {
            if (e.kind == Kind::map) continue;
            if (e.doc != nullptr) {
                s.docs.push_back({e.path, e.unit, e.doc});
                continue;
            }
            const auto doc = std::find_if(std::begin(key_docs), std::end(key_docs),
                                          [&](const KeyDoc& d) { return d.path == e.path; });
            if (doc == std::end(key_docs)) {
                throw std::logic_error("scene schema: no unit and meaning for key '" +
                                       std::string(e.path) + "' in key_docs");
            }
            s.docs.push_back(*doc);
        }
        return s;
    }();
    return instance;
}

std::string key_list(const SchemaNode& node) {
    std::string out;
    for (const std::size_t c : node.children) {
        if (!out.empty()) out += ", ";
        out += schema().nodes[c].name;
    }
    return out;
}

std::string expectation(const SchemaNode& node) {
    const Entry& e = *node.entry;
    switch (e.kind) {
    case Kind::map:
        return "a map with keys " + key_list(node);
    case Kind::text:
        return "a non-empty string";
    case Kind::flag:
        return "true or false";
    case Kind::count:
        return describe_range(e.range, "an integer");
    case Kind::seed:
        return "a non-negative integer";
    case Kind::real:
        return describe_range(e.range, "a number");
    case Kind::step:
        return describe_range(e.range, "a number of seconds") + " or 'auto'";
    case Kind::same_or_real:
        return describe_range(e.range, "a number") + " or '" + std::string(same_word) + "'";
    case Kind::choice: {
        std::string out = "one of ";
        for (std::size_t i = 0; i < e.choices.size(); ++i) {
            out += (i == 0 ? "'" : ", '") + std::string(e.choices[i].name) + "'";
        }
        return out;
    }
    }
    return {};
}

const std::vector<std::string>& all_paths() {
    static const std::vector<std::string> paths = [] {
        std::vector<std::string> out;
        for (const Entry& e : schema().entries)
            out.emplace_back(e.path);
        return out;
    }();
    return paths;
}

} // namespace schema

namespace {

using schema::Entry;
using schema::Kind;

/// `s` in backticks (Markdown code), built by appending (GCC 12 warns, falsely, about
/// "`" + std::string&&).
std::string code(std::string_view s) {
    std::string out = "`";
    out += s;
    out += '`';
    return out;
}

/// The accepted interval alone: "> 0", ">= 0", "[1, 1000]", "(0, 0.5]"; "" for any number.
std::string range_text(const schema::Range& r) {
    const std::string s = schema::describe_range(r, "");
    return s.starts_with(" in ") ? s.substr(4) : s.empty() ? "any" : s.substr(1);
}

std::string type_cell(const Entry& e) {
    switch (e.kind) {
    case Kind::map:
        return "map";
    case Kind::text:
        return "string";
    case Kind::flag:
        return "bool";
    case Kind::count:
    case Kind::seed:
        return "integer";
    case Kind::real:
        return "number";
    case Kind::choice:
        return "enum";
    case Kind::step:
        return "number or `auto`";
    case Kind::same_or_real:
        return "number or " + code(schema::same_word);
    }
    return {};
}

std::string accepted_cell(const Entry& e) {
    switch (e.kind) {
    case Kind::map:
        return {};
    case Kind::text:
        return "non-empty";
    case Kind::flag:
        return "`true`, `false`";
    case Kind::seed:
        return "0 ... 2^64 - 1";
    case Kind::count:
    case Kind::real:
        return range_text(e.range);
    case Kind::step:
        return range_text(e.range) + " or `auto`";
    case Kind::same_or_real:
        return range_text(e.range) + " or " + code(schema::same_word);
    case Kind::choice: {
        std::string out;
        for (const schema::Choice& c : e.choices)
            out += (out.empty() ? "" : ", ") + code(c.name);
        return out;
    }
    }
    return {};
}

/// The value of e in a default Scene, as written in a scene file.
std::string default_value(const Entry& e) {
    Scene d;
    switch (e.kind) {
    case Kind::map:
        break;
    case Kind::text:
        return code(e.text(d));
    case Kind::flag:
        return e.flag(d) ? "`true`" : "`false`";
    case Kind::count:
        return std::to_string(e.count(d));
    case Kind::seed:
        return std::to_string(e.seed(d));
    case Kind::real:
    case Kind::step:
        return text::format_short(e.real(d));
    case Kind::choice:
        for (const schema::Choice& c : e.choices)
            if (c.value == e.get_choice(d)) return code(c.name);
        break;
    case Kind::same_or_real: {
        const std::optional<double>& v = e.maybe(d);
        return v ? text::format_short(*v) : code(schema::same_word);
    }
    }
    return {};
}

/// "required" when the key must always be given; otherwise its default, and the optional map
/// whose presence makes it required, if any.
std::string default_cell(const Entry& e) {
    if (!e.required) return default_value(e);
    for (std::string_view p = text::parent_key(e.path); !p.empty(); p = text::parent_key(p)) {
        for (const Entry& m : schema::schema().entries) {
            if (m.path == p && !m.required) {
                return default_value(e) + "; required if " + code(p) + " is given";
            }
        }
    }
    return "required";
}

std::string without_backticks(std::string s) {
    std::erase(s, '`');
    return s;
}

} // namespace

std::string scene_keys_table(bool markdown) {
    const schema::Schema& sc = schema::schema();
    std::vector<std::vector<std::string>> rows;
    rows.push_back({"key", "type", "unit", "default", "accepted", "meaning"});
    std::size_t doc = 0;
    for (const Entry& e : sc.entries) {
        if (e.kind == Kind::map) continue;
        const schema::KeyDoc& d = sc.docs[doc++];
        rows.push_back({code(e.path), type_cell(e), std::string(d.unit), default_cell(e),
                        accepted_cell(e), std::string(d.meaning)});
    }
    std::string out;
    if (markdown) {
        for (std::size_t r = 0; r < rows.size(); ++r) {
            for (const std::string& cell : rows[r])
                out += "| " + cell + " ";
            out += "|\n";
            if (r == 0) out += "|---|---|---|---|---|---|\n";
        }
        return out;
    }
    std::vector<std::size_t> width(rows.front().size() - 1, 0);
    for (auto& row : rows) {
        for (std::string& cell : row)
            cell = without_backticks(cell);
        for (std::size_t c = 0; c < width.size(); ++c)
            width[c] = std::max(width[c], row[c].size());
    }
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t c = 0; c < width.size(); ++c)
            line += row[c] + std::string(width[c] - row[c].size() + 2, ' ');
        out += line + row.back() + "\n";
    }
    return out;
}

} // namespace gs::engine

namespace gs::engine {

std::vector<std::string> scene_key_list() {
    std::vector<std::string> out;
    for (const schema::Entry& e : schema::schema().entries)
        if (e.kind != schema::Kind::map) out.emplace_back(e.path);
    return out;
}

bool is_scene_key(const std::string& dotted) {
    const std::vector<schema::Entry>& entries = schema::schema().entries;
    return std::any_of(entries.begin(), entries.end(), [&](const schema::Entry& e) {
        return e.kind != schema::Kind::map && e.path == dotted;
    });
}

} // namespace gs::engine
