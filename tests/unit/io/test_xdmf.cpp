// The XDMF sidecar (engine/io/xdmf.hpp): written beside the run file by run_scene, well-formed
// XML, every DataItem a whole dataset (of the run file or of the views file beside it) with the
// stated shape, number type and precision; the views file's virtual datasets read back the run
// file's values (each frame's positions and spins, the walls' points, the field's u); each grid's
// attributes have as many values as the grid has points or cells; the field lies in the x-y
// plane; the frames' times are the file's. Also: no sidecar for a file with neither frames nor a
// field, and a clear error for a dataset of the wrong shape. tests/clients/paraview_xdmf.py
// opens the same files in ParaView's two readers.
#include "engine/io/xdmf.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "xml_lite.hpp"

namespace fs = std::filesystem;
namespace L = gs::engine::layout;
using Catch::Matchers::Contains;
using gs::engine::io::RunFileReader;
using gs::engine::io::RunFileWriter;
using gs::test::xml::Element;

namespace {

class Scratch {
  public:
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "gs_xdmf_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::size_t> sizes(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::size_t> v;
    for (std::size_t x; in >> x;)
        v.push_back(x);
    return v;
}

std::size_t product(const std::vector<std::size_t>& d) {
    std::size_t n = 1;
    for (const std::size_t x : d)
        n *= x;
    return n;
}

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \n\t");
    const auto e = s.find_last_not_of(" \n\t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

/// The run file and the views file beside it, as the sidecar names them.
struct Files {
    const RunFileReader& run;
    const RunFileReader& views;
    std::string run_name, views_name;
};

/// Checks one DataItem against the file it names and returns its declared shape. Every HDF item
/// is a whole dataset (no HyperSlab or Function: ParaView's Xdmf3 reader crashes on them); the
/// declared shape is the dataset's, possibly with leading extents of 1.
std::vector<std::size_t> check_item(const Element& d, const Files& f) {
    REQUIRE(d.name == "DataItem");
    const std::vector<std::size_t> dims = sizes(d.attr("Dimensions"));
    REQUIRE_FALSE(dims.empty());
    REQUIRE(d.attr("ItemType").empty());
    REQUIRE(d.kids("DataItem").empty());
    if (d.attr("Format") == "XML") {
        std::istringstream in(d.text);
        std::size_t n = 0;
        for (double x; in >> x;)
            ++n;
        CHECK(n == product(dims));
        return dims;
    }
    REQUIRE(d.attr("Format") == "HDF");
    const std::string ref = trimmed(d.text);
    const std::size_t colon = ref.find(':');
    REQUIRE(colon != std::string::npos);
    const std::string file = ref.substr(0, colon);
    REQUIRE((file == f.run_name || file == f.views_name));
    const RunFileReader& r = file == f.run_name ? f.run : f.views;
    const std::string path = ref.substr(colon + 1);
    INFO("dataset " << file << ":" << path);
    REQUIRE(r.has(path));
    const gs::engine::io::DatasetInfo info = r.info(path);
    std::vector<std::size_t> stripped = dims;
    while (stripped.size() > info.dims.size() && stripped.front() == 1)
        stripped.erase(stripped.begin());
    CHECK(info.dims == stripped);
    const std::string type = d.attr("NumberType");
    CHECK(type == (info.kind == 'f' ? "Float" : info.kind == 'u' ? "UInt" : "Int"));
    CHECK(std::to_string(info.bytes) == d.attr("Precision"));
    return dims;
}

/// The values of a DataItem that names a dataset.
std::vector<double> values(const Element& d, const Files& f) {
    const std::string ref = trimmed(d.text);
    const std::size_t colon = ref.find(':');
    const RunFileReader& r = ref.substr(0, colon) == f.run_name ? f.run : f.views;
    return r.read_doubles(ref.substr(colon + 1));
}

struct Summary {
    std::size_t frames = 0;   // steps of the temporal collection
    bool final_state = false; // one spatial collection "final state"
    bool walls = false, field = false;
    std::vector<std::string> grain_attrs, field_attrs;
};

const Element* attribute_named(const Element& g, const std::string& name) {
    for (const Element* a : g.kids("Attribute"))
        if (a->attr("Name") == name) return a;
    return nullptr;
}

/// Checks one uniform grid: its geometry's points (or the topology's cells) match every
/// attribute's extents, and the values are the run file's (frame k, or the final state if k < 0).
void check_grid(const Element& g, const Files& f, long k, std::vector<std::string>& names) {
    const auto topo = g.kids("Topology");
    REQUIRE(topo.size() == 1);
    const auto geo = g.kids("Geometry");
    REQUIRE(geo.size() == 1);
    const std::string tt = topo[0]->attr("TopologyType");
    const std::string name = g.attr("Name");
    if (tt == "Polyvertex") {
        const std::size_t n = sizes(topo[0]->attr("NumberOfElements")).at(0);
        CHECK(topo[0]->attr("NodesPerElement") == "1");
        // The connectivity: point i is cell i (without it the Xdmf3 reader makes no cells).
        const auto conn = topo[0]->kids("DataItem");
        REQUIRE(conn.size() == 1);
        CHECK(check_item(*conn[0], f) == std::vector<std::size_t>{n});
        const std::vector<double> ids = values(*conn[0], f);
        for (std::size_t i = 0; i < ids.size(); ++i)
            REQUIRE(ids[i] == static_cast<double>(i));
        REQUIRE(geo[0]->attr("GeometryType") == "XY");
        const auto items = geo[0]->kids("DataItem");
        REQUIRE(items.size() == 1);
        CHECK(check_item(*items[0], f) == std::vector<std::size_t>{n, 2});
        // The points are the run file's, value for value.
        std::vector<double> want;
        if (name == "walls") {
            const std::vector<double> x = f.run.read_doubles(L::kWallX0),
                                      y = f.run.read_doubles(L::kWallY);
            for (std::size_t i = 0; i < x.size(); ++i)
                want.insert(want.end(), {x[i], y[i]});
        } else {
            REQUIRE(name == "grains");
            if (k < 0) {
                want = f.run.read_doubles(L::kFinalPosition);
            } else {
                const std::vector<double> all = f.run.read_doubles(L::kFramePositions);
                want.assign(all.begin() + static_cast<std::ptrdiff_t>(k * n * 2),
                            all.begin() + static_cast<std::ptrdiff_t>((k + 1) * n * 2));
            }
        }
        CHECK(values(*items[0], f) == want);
        for (const Element* a : g.kids("Attribute")) {
            names.push_back(a->attr("Name"));
            CHECK(a->attr("Center") == "Node");
            const auto ai = a->kids("DataItem");
            REQUIRE(ai.size() == 1);
            const std::vector<std::size_t> d = check_item(*ai[0], f);
            CHECK(d.at(0) == n);
            CHECK(d.size() == (a->attr("AttributeType") == "Vector" ? 2u : 1u));
        }
        if (name == "grains" && k >= 0) {
            const Element* spin = attribute_named(g, "spin");
            REQUIRE(spin != nullptr);
            const std::vector<double> w = f.run.read_doubles(L::kFrameOmegas);
            CHECK(values(*spin->kids("DataItem")[0], f) ==
                  std::vector<double>(w.begin() + static_cast<std::ptrdiff_t>(k * n),
                                      w.begin() + static_cast<std::ptrdiff_t>((k + 1) * n)));
        }
    } else {
        // One layer of cells in the x-y plane: 2 x (ny+1) x (nx+1) nodes (z, y, x).
        REQUIRE(tt == "3DCoRectMesh");
        const std::vector<std::size_t> nodes = sizes(topo[0]->attr("Dimensions"));
        REQUIRE(nodes.size() == 3);
        CHECK(nodes[0] == 2);
        REQUIRE(geo[0]->attr("GeometryType") == "ORIGIN_DXDYDZ");
        const auto items = geo[0]->kids("DataItem");
        REQUIRE(items.size() == 2);
        for (const Element* i : items)
            CHECK(check_item(*i, f) == std::vector<std::size_t>{3});
        const std::vector<std::size_t> cells = {1, nodes[1] - 1, nodes[2] - 1};
        const std::string g0 = L::kDisplacement;
        const double cell = f.run.attr_double(g0, L::kFieldCellSize);
        const std::vector<std::size_t> fd = f.run.info(L::member(g0.c_str(), L::kFieldUx)).dims;
        CHECK(cells[1] == fd.at(0));
        CHECK(cells[2] == fd.at(1));
        std::istringstream org(items[0]->text), sp(items[1]->text);
        double oz = 0, oy = 1, ox = 1, dz = 0, dy = 0, dx = 0;
        org >> oz >> oy >> ox;
        sp >> dz >> dy >> dx;
        CHECK(ox == 0.0);
        CHECK(oy == 0.0);
        CHECK(oz == -cell); // z in [-cell, 0]: the layer ends at the grains' plane
        CHECK(dx == cell);
        CHECK(dy == cell);
        CHECK(dz == cell);
        for (const Element* a : g.kids("Attribute")) {
            names.push_back(a->attr("Name"));
            CHECK(a->attr("Center") == "Cell");
            const auto ai = a->kids("DataItem");
            REQUIRE(ai.size() == 1);
            std::vector<std::size_t> d = check_item(*ai[0], f);
            if (a->attr("AttributeType") == "Vector") {
                CHECK(d.back() == 2);
                d.pop_back();
            }
            CHECK(d == cells);
        }
        // u is (ux, uy) per cell, in the file's order.
        const Element* u = attribute_named(g, "u");
        REQUIRE(u != nullptr);
        const std::vector<double> uv = values(*u->kids("DataItem")[0], f);
        const std::vector<double> ux = f.run.read_doubles(L::member(g0.c_str(), L::kFieldUx)),
                                  uy = f.run.read_doubles(L::member(g0.c_str(), L::kFieldUy));
        REQUIRE(uv.size() == 2 * ux.size());
        for (std::size_t c = 0; c < ux.size(); ++c) {
            CHECK((uv[2 * c] == ux[c] || (std::isnan(uv[2 * c]) && std::isnan(ux[c]))));
            CHECK((uv[2 * c + 1] == uy[c] || (std::isnan(uv[2 * c + 1]) && std::isnan(uy[c]))));
        }
    }
}

/// One step: a spatial collection of grains, walls and field.
void check_step(const Element& step, const Files& f, long k, Summary& s) {
    CHECK(step.attr("GridType") == "Collection");
    CHECK(step.attr("CollectionType") == "Spatial");
    s.grain_attrs.clear();
    s.field_attrs.clear();
    for (const Element* g : step.kids("Grid")) {
        CHECK(g->attr("GridType") == "Uniform");
        const std::string name = g->attr("Name");
        std::vector<std::string> n;
        if (name == "walls") {
            check_grid(*g, f, k, n);
            s.walls = true;
        } else if (name == "field") {
            check_grid(*g, f, k, s.field_attrs);
            s.field = true;
        } else {
            REQUIRE(name == "grains");
            check_grid(*g, f, k, s.grain_attrs);
        }
    }
}

Summary check_sidecar(const fs::path& h5file) {
    const fs::path x = gs::engine::io::xdmf_path(h5file.string());
    const fs::path views = gs::engine::io::xdmf_views_path(h5file.string());
    REQUIRE(fs::exists(x));
    REQUIRE(fs::exists(views));
    CHECK_FALSE(fs::exists(x.string() + L::kTmpSuffix));
    CHECK_FALSE(fs::exists(views.string() + L::kTmpSuffix));
    const auto doc = gs::test::xml::parse(slurp(x));
    REQUIRE(doc->name == "Xdmf");
    CHECK(doc->attr("Version") == "3.0");
    const auto domains = doc->kids("Domain");
    REQUIRE(domains.size() == 1);
    const RunFileReader r(h5file.string());
    const RunFileReader v(views.string());
    const Files f{r, v, h5file.filename().string(), views.filename().string()};
    Summary s;
    const auto top = domains[0]->kids("Grid");
    REQUIRE(top.size() == 1);
    const Element& g = *top[0];
    REQUIRE(g.attr("GridType") == "Collection");
    if (g.attr("CollectionType") == "Temporal") {
        CHECK(g.attr("Name") == "run");
        const std::vector<double> times = r.read_doubles(L::kFrameTimes);
        const auto frames = g.kids("Grid");
        REQUIRE(frames.size() == times.size());
        for (std::size_t k = 0; k < frames.size(); ++k) {
            const auto t = frames[k]->kids("Time");
            REQUIRE(t.size() == 1);
            CHECK(std::strtod(t[0]->attr("Value").c_str(), nullptr) == times[k]);
            check_step(*frames[k], f, static_cast<long>(k), s);
        }
        s.frames = frames.size();
    } else {
        CHECK(g.attr("Name") == "final state");
        CHECK(g.kids("Time").empty());
        check_step(g, f, -1, s);
        s.final_state = true;
    }
    return s;
}

gs::engine::Scene short_scene(int snapshot_every) {
    gs::engine::Scene s =
        gs::engine::load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/small.yaml");
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 2;
    s.output.block_cycles = 1;
    s.output.snapshot_every = snapshot_every;
    return s;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
}

} // namespace

TEST_CASE("xdmf: the sidecar of a run with frames describes every frame and the field", "[xdmf]") {
    Scratch dir;
    gs::engine::RunOptions o;
    o.out_file = (dir.path() / "run.h5").string();
    const gs::engine::RunSummary sum = gs::engine::run_scene(short_scene(1), o);
    CHECK(sum.xdmf_error.empty());
    CHECK(gs::engine::io::xdmf_path(o.out_file) == (dir.path() / "run.xdmf").string());
    const Summary s = check_sidecar(dir.path() / "run.h5");
    CHECK(s.frames == 3); // 1 + 2 cycles, a frame after each
    CHECK_FALSE(s.final_state);
    CHECK(s.walls);
    CHECK(s.field);
    for (const char* a : {"velocity", "radius", "spin"})
        CHECK(has(s.grain_attrs, a));
    for (const char* a : {"u", "ux", "uy", "ux_se", "uy_se", "area_fraction", "jx", "jy"})
        CHECK(has(s.field_attrs, a));
    // The spin frames are the engine's: the last frame equals the final state.
    const RunFileReader r(o.out_file);
    std::vector<std::size_t> d;
    const std::vector<double> w = r.read_doubles(L::kFrameOmegas, &d);
    REQUIRE(d == std::vector<std::size_t>{3, 150});
    const std::vector<double> fin = r.read_doubles(L::kFinalOmega);
    CHECK(std::vector<double>(w.end() - 150, w.end()) == fin);
}

TEST_CASE("xdmf: without frames the sidecar holds the final state, walls and field", "[xdmf]") {
    Scratch dir;
    gs::engine::RunOptions o;
    o.out_file = (dir.path() / "run.h5").string();
    gs::engine::run_scene(short_scene(0), o);
    const Summary s = check_sidecar(dir.path() / "run.h5");
    CHECK(s.frames == 0);
    CHECK(s.final_state);
    CHECK(s.walls);
    CHECK(s.field);
    for (const char* a : {"velocity", "radius", "spin"})
        CHECK(has(s.grain_attrs, a));
}

TEST_CASE("xdmf: the run writes its sidecar before the run file gets its final name", "[xdmf]") {
    // A kill after the run file's rename must not leave a finished run with a partial sidecar:
    // the sidecar pair is read from the tmp file and put in place first, naming the final file.
    Scratch dir;
    const std::string f = (dir.path() / "run.h5").string();
    bool pair_before_rename = false;
    {
        RunFileWriter w(f);
        const std::vector<double> pos(3 * 5 * 2, 1.0), t = {0, 1, 2}, rad(5, 1.0);
        w.write(L::kFramePositions, pos, {3, 5, 2});
        w.write(L::kFrameTimes, t, {3});
        w.write(L::kGrainRadius, rad, {5});
        w.commit("", [&](const std::string& tmp, const std::string& target) {
            CHECK(gs::engine::io::write_xdmf(target, tmp) == (dir.path() / "run.xdmf").string());
            pair_before_rename = !fs::exists(target) && fs::exists(dir.path() / "run.xdmf") &&
                                 fs::exists(dir.path() / "run.xdmf.h5");
        });
    }
    CHECK(pair_before_rename);
    std::ifstream in(dir.path() / "run.xdmf");
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(xml.find("run.h5:") != std::string::npos);
    CHECK(xml.find(".tmp") == std::string::npos);
    CHECK(gs::test::xml::parse(xml)->name == "Xdmf");
    CHECK_NOTHROW(RunFileReader((dir.path() / "run.xdmf.h5").string()));
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf.tmp"));
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf.h5.tmp"));
}

TEST_CASE("xdmf: a file with neither frames nor field gets no sidecar", "[xdmf]") {
    Scratch dir;
    const std::string f = (dir.path() / "run.h5").string();
    {
        RunFileWriter w(f);
        w.create_group(L::kParameters);
        w.attr(L::kParameters, L::kGammaN, 1.0);
        w.commit();
    }
    CHECK(gs::engine::io::write_xdmf(f).empty());
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf"));
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf.h5"));
    CHECK(gs::engine::io::xdmf_views_path("a/run.h5") == "a/run.xdmf.h5");
    CHECK(gs::engine::io::xdmf_path("a/run.failed.h5") == "a/run.failed.xdmf");
    CHECK(gs::engine::io::xdmf_path("a/data") == "a/data.xdmf");
}

TEST_CASE("xdmf: a frame dataset of the wrong shape is named in the error", "[xdmf]") {
    Scratch dir;
    const std::string f = (dir.path() / "run.h5").string();
    {
        RunFileWriter w(f);
        const std::vector<double> pos(3 * 5 * 2, 1.0), vel(2 * 5 * 2, 0.0), t = {0, 1, 2},
                                                                            rad(5, 1.0);
        w.write(L::kFramePositions, pos, {3, 5, 2});
        w.write(L::kFrameTimes, t, {3});
        w.write(L::kFrameVelocities, vel, {2, 5, 2});
        w.write(L::kGrainRadius, rad, {5});
        w.commit();
    }
    REQUIRE_THROWS_WITH(gs::engine::io::write_xdmf(f),
                        Contains("run.h5") && Contains("/particles/grains/velocity/value") &&
                            Contains("[2 5 2]"));
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf"));
    CHECK_FALSE(fs::exists(dir.path() / "run.xdmf.h5"));
}

TEST_CASE("xdmf: the test's XML reader rejects malformed XML", "[xdmf]") {
    for (const char* bad : {"<a><b></a>", "<a x=1/>", "<a>&foo;</a>", "<a/><b/>",
                            "<a x='1' x='2'/>", "<a>1 < 2</a>", "text<a/>", "<a>"})
        CHECK_THROWS(gs::test::xml::parse(bad));
    CHECK(gs::test::xml::parse("<?xml version=\"1.0\"?>\n<!-- c -->\n<a k=\"&amp;\"><b/>t</a>")
              ->attr("k") == "&");
}
