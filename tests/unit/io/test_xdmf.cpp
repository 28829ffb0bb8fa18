// The XDMF sidecar (engine/io/xdmf.hpp): written beside the run file by run_scene, well-formed
// XML, and every dataset it references exists in the HDF5 file with the stated shape, number
// type and precision; hyperslabs select inside their dataset; each grid's attributes have as many
// values as the grid has points or cells; the frames' times are the file's. Also: no sidecar for
// a file with neither frames nor a field, and a clear error for a dataset of the wrong shape.
#include "engine/io/xdmf.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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

/// Checks one DataItem recursively against the file and returns the shape it yields.
std::vector<std::size_t> check_item(const Element& d, const RunFileReader& r,
                                    const std::string& h5) {
    REQUIRE(d.name == "DataItem");
    const std::vector<std::size_t> dims = sizes(d.attr("Dimensions"));
    REQUIRE_FALSE(dims.empty());
    const std::string item = d.attr("ItemType");
    if (item == "HyperSlab") {
        const auto kids = d.kids("DataItem");
        REQUIRE(kids.size() == 2);
        REQUIRE(kids[0]->attr("Format") == "XML");
        const std::vector<std::size_t> sel = sizes(kids[0]->text);
        const std::vector<std::size_t> src = check_item(*kids[1], r, h5);
        const std::size_t rank = src.size();
        REQUIRE(sizes(kids[0]->attr("Dimensions")) == std::vector<std::size_t>{3, rank});
        REQUIRE(sel.size() == 3 * rank);
        std::vector<std::size_t> count;
        for (std::size_t k = 0; k < rank; ++k) {
            const std::size_t start = sel[k], stride = sel[rank + k], n = sel[2 * rank + k];
            CHECK(stride == 1);
            CHECK(start + n <= src[k]);
            if (k == 0)
                CHECK(n == 1);
            else
                count.push_back(n);
        }
        // The frame index (count 1) is dropped: the slab is one frame's [N][2] or [N].
        CHECK(count == dims);
        return dims;
    }
    if (item == "Function") {
        CHECK(d.attr("Function") == "JOIN($0, $1)");
        const auto kids = d.kids("DataItem");
        REQUIRE(kids.size() == 2);
        std::vector<std::size_t> a = check_item(*kids[0], r, h5);
        CHECK(check_item(*kids[1], r, h5) == a);
        a.push_back(2);
        CHECK(a == dims);
        return dims;
    }
    REQUIRE(item.empty());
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
    CHECK(ref.substr(0, colon) == h5);
    const std::string path = ref.substr(colon + 1);
    INFO("dataset " << path);
    REQUIRE(r.has(path));
    const gs::engine::io::DatasetInfo info = r.info(path);
    CHECK(info.dims == dims);
    const std::string type = d.attr("NumberType");
    CHECK(type == (info.kind == 'f' ? "Float" : info.kind == 'u' ? "UInt" : "Int"));
    CHECK(std::to_string(info.bytes) == d.attr("Precision"));
    return dims;
}

struct Summary {
    std::size_t frames = 0;   // grids in the temporal collection
    bool final_state = false; // the "grains (final state)" grid
    bool walls = false, field = false;
    std::vector<std::string> grain_attrs, field_attrs;
};

/// Checks one uniform grid: its geometry's points (or the topology's cells) match every
/// attribute's first extent(s).
void check_grid(const Element& g, const RunFileReader& r, const std::string& h5,
                std::vector<std::string>& names) {
    const auto topo = g.kids("Topology");
    REQUIRE(topo.size() == 1);
    const auto geo = g.kids("Geometry");
    REQUIRE(geo.size() == 1);
    const std::string tt = topo[0]->attr("TopologyType");
    if (tt == "Polyvertex") {
        const std::size_t n = sizes(topo[0]->attr("NumberOfElements")).at(0);
        CHECK(topo[0]->attr("NodesPerElement") == "1");
        REQUIRE(geo[0]->attr("GeometryType") == "XY");
        const auto items = geo[0]->kids("DataItem");
        REQUIRE(items.size() == 1);
        CHECK(check_item(*items[0], r, h5) == std::vector<std::size_t>{n, 2});
        for (const Element* a : g.kids("Attribute")) {
            names.push_back(a->attr("Name"));
            CHECK(a->attr("Center") == "Node");
            const auto ai = a->kids("DataItem");
            REQUIRE(ai.size() == 1);
            const std::vector<std::size_t> d = check_item(*ai[0], r, h5);
            CHECK(d.at(0) == n);
            CHECK(d.size() == (a->attr("AttributeType") == "Vector" ? 2u : 1u));
        }
    } else {
        REQUIRE(tt == "2DCoRectMesh");
        const std::vector<std::size_t> nodes = sizes(topo[0]->attr("Dimensions"));
        REQUIRE(nodes.size() == 2);
        REQUIRE(geo[0]->attr("GeometryType") == "ORIGIN_DXDY");
        const auto items = geo[0]->kids("DataItem");
        REQUIRE(items.size() == 2);
        for (const Element* i : items)
            CHECK(check_item(*i, r, h5) == std::vector<std::size_t>{2});
        const std::vector<std::size_t> cells = {nodes[0] - 1, nodes[1] - 1};
        const double cell = r.attr_double(L::kDisplacement, L::kFieldCellSize);
        std::istringstream sp(items[1]->text);
        double dy = 0, dx = 0;
        sp >> dy >> dx;
        CHECK(dx == cell);
        CHECK(dy == cell);
        for (const Element* a : g.kids("Attribute")) {
            names.push_back(a->attr("Name"));
            CHECK(a->attr("Center") == "Cell");
            const auto ai = a->kids("DataItem");
            REQUIRE(ai.size() == 1);
            std::vector<std::size_t> d = check_item(*ai[0], r, h5);
            if (a->attr("AttributeType") == "Vector") {
                CHECK(d.back() == 2);
                d.pop_back();
            }
            CHECK(d == cells);
        }
    }
}

Summary check_sidecar(const fs::path& h5file) {
    const fs::path x = gs::engine::io::xdmf_path(h5file.string());
    REQUIRE(fs::exists(x));
    const auto doc = gs::test::xml::parse(slurp(x));
    REQUIRE(doc->name == "Xdmf");
    CHECK(doc->attr("Version") == "3.0");
    const auto domains = doc->kids("Domain");
    REQUIRE(domains.size() == 1);
    const RunFileReader r(h5file.string());
    const std::string h5 = h5file.filename().string();
    Summary s;
    for (const Element* g : domains[0]->kids("Grid")) {
        const std::string name = g->attr("Name");
        if (g->attr("GridType") == "Collection") {
            CHECK(name == "grains");
            CHECK(g->attr("CollectionType") == "Temporal");
            const std::vector<double> times = r.read_doubles(L::kFrameTimes);
            const auto frames = g->kids("Grid");
            REQUIRE(frames.size() == times.size());
            for (std::size_t k = 0; k < frames.size(); ++k) {
                const auto t = frames[k]->kids("Time");
                REQUIRE(t.size() == 1);
                CHECK(std::strtod(t[0]->attr("Value").c_str(), nullptr) == times[k]);
                s.grain_attrs.clear();
                check_grid(*frames[k], r, h5, s.grain_attrs);
            }
            s.frames = frames.size();
        } else {
            CHECK(g->attr("GridType") == "Uniform");
            if (name == "walls") {
                std::vector<std::string> n;
                check_grid(*g, r, h5, n);
                s.walls = true;
            } else if (name == "field") {
                check_grid(*g, r, h5, s.field_attrs);
                s.field = true;
            } else {
                CHECK(name == "grains (final state)");
                check_grid(*g, r, h5, s.grain_attrs);
                s.final_state = true;
            }
        }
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
}

TEST_CASE("xdmf: the test's XML reader rejects malformed XML", "[xdmf]") {
    for (const char* bad : {"<a><b></a>", "<a x=1/>", "<a>&foo;</a>", "<a/><b/>",
                            "<a x='1' x='2'/>", "<a>1 < 2</a>", "text<a/>", "<a>"})
        CHECK_THROWS(gs::test::xml::parse(bad));
    CHECK(gs::test::xml::parse("<?xml version=\"1.0\"?>\n<!-- c -->\n<a k=\"&amp;\"><b/>t</a>")
              ->attr("k") == "&");
}
