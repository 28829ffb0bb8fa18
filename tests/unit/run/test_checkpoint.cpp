// Checkpoint and restart of one run (schedule.checkpoint_every, engine/io/checkpoint.hpp): a run
// stopped after K cycles (RunOptions::stop_after_cycles, as a kill would leave it) and run again
// resumes from its last checkpoint and writes a run file equal, bit for bit in every dataset and
// attribute outside /provenance, to that of the uninterrupted run: velocity Verlet with
// Haff-Werner friction, Gear-6 with Cundall-Strack springs (contact history, derivative columns)
// and Verlet with Cundall-Strack, and a flat bottom (container.bottom: flat), stopped at a
// checkpoint and between two. A checkpoint of another
// model version or scene is refused (InputError naming the file and what differs) and left
// alone; a damaged or truncated one is ignored with a warning and the run starts over; the
// checkpoint is gone once the run completes; checkpoint_every = 0 writes none.
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace gs::engine;
namespace fs = std::filesystem;

namespace {

class Scratch {
  public:
    Scratch() {
        std::string pattern = (fs::temp_directory_path() / "gs_ckpt_XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

/// tests/data/sweeps/tiny_scene.yaml (150 grains) with 1 + 5 cycles, blocks of 2 cycles, particle
/// frames every cycle, a checkpoint every 2 cycles: the checkpoints (after cycles 2 and 4) fall
/// inside a block of the field, so its open block and previous snapshot are carried too.
Scene scene(bool gear6, bool cundall_strack) {
    Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 5;
    s.output.block_cycles = 2;
    s.output.snapshot_every = 1;
    s.schedule.checkpoint_every = 2;
    if (gear6) {
        s.integrator.kind = IntegratorKind::gear6;
        s.integrator.dt = 1.0e-5;
    }
    if (cundall_strack) s.material.tangential = TangentialLaw::cundall_strack;
    return s;
}

RunSummary run(const Scene& s, const std::string& out, long stop_after = 0,
               std::vector<std::string>* warnings = nullptr) {
    RunOptions o;
    o.out_file = out;
    o.stop_after_cycles = stop_after;
    o.warn = [warnings](const std::string& w) {
        if (warnings) warnings->push_back(w);
    };
    return run_scene(s, o);
}

std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::string& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

/// The attributes of obj in both files, as bits (numeric) or text.
void compare_attrs(const io::RunFileReader& a, const io::RunFileReader& b, const std::string& obj,
                   long& compared) {
    const auto na = a.attr_names(obj);
    REQUIRE(na == b.attr_names(obj));
    for (const std::string& n : na) {
        INFO(obj << " @" << n);
        bool numeric = true;
        std::vector<double> va;
        try {
            va = a.attr_doubles(obj, n);
        } catch (const std::exception&) {
            numeric = false;
        }
        if (numeric)
            CHECK(same_bits(va, b.attr_doubles(obj, n)));
        else
            CHECK(a.attr_string(obj, n) == b.attr_string(obj, n));
        ++compared;
    }
}

/// Every group, dataset and attribute outside /provenance equal, bit for bit (h5diff
/// --exclude-path /provenance, without the tool). Returns the number of objects compared.
long compare_tree(const io::RunFileReader& a, const io::RunFileReader& b, const std::string& g) {
    long compared = 0;
    const auto names = a.list(g);
    REQUIRE(names == b.list(g));
    compare_attrs(a, b, g, compared);
    for (const std::string& n : names) {
        const std::string p = (g == "/" ? "/" : g + "/") + n;
        if (p == "/provenance") continue;
        INFO(p);
        if (a.is_group(p)) {
            REQUIRE(b.is_group(p));
            compared += compare_tree(a, b, p);
            continue;
        }
        const io::DatasetInfo ia = a.info(p), ib = b.info(p);
        REQUIRE(ia.kind == ib.kind);
        REQUIRE(ia.dims == ib.dims);
        if (ia.kind == 's') {
            CHECK(a.read_string(p) == b.read_string(p));
        } else {
            CHECK(same_bits(a.read_doubles(p), b.read_doubles(p)));
            if (ia.kind != 'f') CHECK(a.read_int64(p) == b.read_int64(p)); // exact beyond 2^53
        }
        compare_attrs(a, b, p, compared);
        ++compared;
    }
    return compared;
}

void require_same_run(const std::string& fa, const std::string& fb) {
    const io::RunFileReader a(fa), b(fb);
    // The run file's groups (docs/run-file.md) are all there, and many objects were compared.
    CHECK(compare_tree(a, b, "/") > 50);
}

/// Reference run, then: stopped after 4 cycles (at the checkpoint of cycle 4) and resumed; and
/// stopped after 3 (between checkpoints: the one of cycle 2 is used) and resumed.
void check_resume(const Scene& s) {
    Scratch dir;
    const std::string ref = dir.file("ref.h5");
    const RunSummary r0 = run(s, ref);
    REQUIRE(r0.resumed_at == -1);
    CHECK(r0.checkpoints == 2); // after cycles 2 and 4 (none after the last)
    CHECK_FALSE(fs::exists(io::checkpoint_path(ref)));

    for (const long stop : {4L, 3L}) {
        INFO("stopped after " << stop << " cycles");
        const std::string out = dir.file("run" + std::to_string(stop) + ".h5");
        const RunSummary a = run(s, out, stop);
        REQUIRE(a.stopped);
        CHECK_FALSE(fs::exists(out));
        REQUIRE(fs::exists(io::checkpoint_path(out)));
        std::vector<std::string> warnings;
        const RunSummary b = run(s, out, 0, &warnings);
        CHECK(warnings.empty());
        CHECK(b.resumed_at == (stop == 4 ? 4 : 2));
        CHECK(b.steps == r0.steps);
        CHECK(b.rebuilds == r0.rebuilds);
        CHECK_FALSE(fs::exists(io::checkpoint_path(out))); // removed at the end
        REQUIRE(fs::exists(out));
        require_same_run(ref, out);
        const io::RunFileReader rd(out);
        CHECK(rd.attr_int("/provenance", "resumed_at_cycle") == b.resumed_at);
    }
}

} // namespace

TEST_CASE("checkpoint resume is bit-identical with velocity Verlet and Haff-Werner friction",
          "[checkpoint]") {
    check_resume(scene(false, false));
}

TEST_CASE("checkpoint resume is bit-identical with Gear-6 and Cundall-Strack springs",
          "[checkpoint]") {
    check_resume(scene(true, true));
}

TEST_CASE("checkpoint resume is bit-identical with velocity Verlet and Cundall-Strack springs",
          "[checkpoint]") {
    check_resume(scene(false, true));
}

TEST_CASE("checkpoint resume is bit-identical with a flat bottom", "[checkpoint]") {
    // container.bottom: flat replaces the bottom row of wall particles by a flat floor: the bed
    // rests on it, so the floor's pair list and its Cundall-Strack springs (one of the contact
    // history's five lists, engine/neighbor/contact_history.hpp) are part of the saved state.
    Scene s = scene(false, true);
    s.container.bottom = BottomKind::flat;
    check_resume(s);
}

TEST_CASE("a checkpoint of another model version or scene is refused and left alone",
          "[checkpoint]") {
    Scratch dir;
    const Scene s = scene(false, false);
    const std::string out = dir.file("run.h5");
    const std::string ckpt = io::checkpoint_path(out);
    REQUIRE(run(s, out, 2).stopped);
    REQUIRE(fs::exists(ckpt));
    const std::string text = to_canonical_yaml(s);
    const io::CheckpointId mine{build::model_version, io::fnv1a64(text.data(), text.size())};
    const auto c = io::read_checkpoint(ckpt, mine);
    REQUIRE(c);
    CHECK(c->cycles == 2);

    SECTION("another model version") {
        io::write_checkpoint(ckpt, {mine.model_version + 1, mine.scene_hash}, c->cycles,
                             c->payload);
        const std::string before = slurp(ckpt);
        try {
            run(s, out);
            FAIL("the checkpoint was used");
        } catch (const gs::InputError& e) {
            const std::string m = e.what();
            CHECK_THAT(m, Catch::Contains(ckpt));
            CHECK_THAT(m,
                       Catch::Contains("model version " + std::to_string(mine.model_version + 1) +
                                       ", this build is model version " +
                                       std::to_string(mine.model_version)));
        }
        CHECK(slurp(ckpt) == before); // never used, never removed
        CHECK_FALSE(fs::exists(out));
    }
    SECTION("another scene") {
        Scene other = s;
        other.material.gamma_n *= 2;
        try {
            run(other, out);
            FAIL("the checkpoint was used");
        } catch (const gs::InputError& e) {
            const std::string m = e.what();
            CHECK_THAT(m, Catch::Contains(ckpt));
            CHECK_THAT(m, Catch::Contains("checkpoint of another scene"));
        }
        CHECK(fs::exists(ckpt));
        CHECK_FALSE(fs::exists(out));
    }
    SECTION("checkpoint_every itself is not part of the identity") {
        Scene every3 = s;
        every3.schedule.checkpoint_every = 3;
        CHECK(to_canonical_yaml(every3) == text);
        Scene off = s;
        off.schedule.checkpoint_every = 0;
        CHECK(to_canonical_yaml(off) == text);
    }
}

TEST_CASE("a damaged or truncated checkpoint is ignored with a warning and the run starts over",
          "[checkpoint]") {
    Scratch dir;
    const Scene s = scene(false, false);
    const std::string ref = dir.file("ref.h5");
    REQUIRE_FALSE(run(s, ref).stopped);
    const std::string out = dir.file("run.h5");
    const std::string ckpt = io::checkpoint_path(out);
    REQUIRE(run(s, out, 2).stopped);
    const std::string good = slurp(ckpt);
    REQUIRE(good.size() > 1000);

    struct Case {
        const char* what;
        std::string bytes;
        const char* reason;
    };
    std::string flipped = good;
    flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
    const std::vector<Case> cases = {
        {"one bit flipped", flipped, "checksum mismatch"},
        {"truncated", good.substr(0, good.size() - 100), "truncated"},
        {"cut inside the header", good.substr(0, 20), "truncated"},
        {"not a checkpoint", std::string(good.size(), 'x'), "magic"},
    };
    // The first case runs to the end (the result is the uninterrupted run's, the damaged file is
    // replaced by the run's own checkpoints and removed at the end); the others stop after one
    // cycle, having started over.
    bool full = true;
    for (const Case& c : cases) {
        INFO(c.what);
        spit(ckpt, c.bytes);
        std::vector<std::string> warnings;
        const RunSummary r = run(s, out, full ? 0 : 1, &warnings);
        REQUIRE(warnings.size() == 1);
        CHECK_THAT(warnings[0], Catch::Contains(ckpt));
        CHECK_THAT(warnings[0], Catch::Contains(c.reason));
        CHECK_THAT(warnings[0], Catch::Contains("the run starts over"));
        CHECK(r.resumed_at == -1);
        if (full) {
            CHECK_FALSE(fs::exists(ckpt));
            require_same_run(ref, out);
            fs::remove(out);
        } else {
            CHECK(r.stopped);
            CHECK(r.steps > 0);
        }
        full = false;
    }
}

TEST_CASE("checkpoint payload entries are checked by name, size and length", "[checkpoint]") {
    io::StateWriter w;
    std::vector<double> v = {1.5, -2.0, 3.25};
    long n = 7;
    w("a.v", v);
    w("a.n", n);
    {
        io::StateReader r(w.bytes());
        std::vector<double> v2;
        long n2 = 0;
        r("a.v", v2);
        r("a.n", n2);
        r.finish();
        CHECK(v2 == v);
        CHECK(n2 == 7);
    }
    {
        io::StateReader r(w.bytes());
        std::vector<double> v2;
        CHECK_THROWS_WITH(r("a.w", v2), Catch::Contains("entry 'a.w'") && Catch::Contains("'a.v'"));
    }
    {
        io::StateReader r(w.bytes());
        std::vector<float> f;
        CHECK_THROWS_WITH(r("a.v", f), Catch::Contains("element size 8, expected 4"));
    }
    {
        const std::string cut = w.bytes().substr(0, w.bytes().size() - 3);
        io::StateReader r(cut);
        std::vector<double> v2;
        long n2 = 0;
        r("a.v", v2);
        CHECK_THROWS_WITH(r("a.n", n2), Catch::Contains("ends early"));
    }
    {
        io::StateReader r(w.bytes());
        std::vector<double> v2;
        r("a.v", v2);
        CHECK_THROWS_WITH(r.finish(), Catch::Contains("left over"));
    }
}

TEST_CASE("checkpoint_every 0 writes no checkpoint", "[checkpoint]") {
    Scratch dir;
    Scene s = scene(false, false);
    s.schedule.checkpoint_every = 0;
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 2;
    const std::string out = dir.file("run.h5");
    const RunSummary r = run(s, out, 2);
    CHECK(r.checkpoints == 0);
    CHECK_FALSE(fs::exists(io::checkpoint_path(out)));
}
