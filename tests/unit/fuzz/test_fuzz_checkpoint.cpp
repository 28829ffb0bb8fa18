// The checkpoint fuzz harness (tests/fuzz/checkpoint_harness.hpp) in the ordinary build: its
// sequence of entries, element sizes included, is that of real checkpoints (Verlet and Gear-6,
// with and without a contact history), so the fuzzer reads what the engine reads; its consistent
// states are accepted by the run's limits; and every committed seed and regression input
// (tests/fuzz/corpus/checkpoint/, tests/fuzz/regressions/checkpoint/) is accepted or refused,
// never a finding.
#include <catch2/catch.hpp>

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/checkpoint_harness.hpp"
#include "../analysis/capture.hpp"
#include "engine/core/version.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

namespace fs = std::filesystem;
namespace ck = gs::fuzz::ckpt;
using namespace gs::engine;

namespace {

// A scratch folder for this file's tests (the shared helper of tests/unit/analysis/capture.hpp).
struct Scratch : gs::analysis::test::ScratchDir {
    Scratch()
        : ScratchDir("gs_fuzzck") {}
};

std::vector<std::pair<std::string, std::uint32_t>> layout(const std::string& payload) {
    std::vector<std::pair<std::string, std::uint32_t>> out;
    for (const ck::Entry& e : ck::entries_of(payload))
        out.emplace_back(e.name, e.size);
    return out;
}

} // namespace

TEST_CASE("fuzz checkpoint harness: the entries of real checkpoints", "[fuzz][checkpoint]") {
    for (const bool gear6 : {false, true}) {
        for (const bool cs : {false, true}) {
            INFO((gear6 ? "Gear-6" : "Verlet") << (cs ? ", Cundall-Strack" : ", Haff-Werner"));
            Scratch dir;
            Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
            s.schedule.transient_cycles = 1;
            s.schedule.averaged_cycles = 2;
            s.schedule.checkpoint_every = 1;
            s.output.snapshot_every = 1;
            if (gear6) {
                s.integrator.kind = IntegratorKind::gear6;
                s.integrator.dt = 1.0e-5;
            }
            if (cs) s.material.tangential = TangentialLaw::cundall_strack;
            RunOptions o;
            o.out_file = dir.file("run.h5");
            o.stop_after_cycles = 1;
            o.warn = [](const std::string&) {};
            REQUIRE(run_scene(s, o).stopped);
            const std::string text = to_canonical_yaml(s);
            const auto c =
                io::read_checkpoint(io::checkpoint_path(o.out_file),
                                    {build::model_version, io::fnv1a64(text.data(), text.size())});
            REQUIRE(c);
            ck::State st;
            io::StateWriter w;
            ck::visit(w, st, gear6);
            CHECK(layout(w.bytes()) == layout(c->payload));
        }
    }
}

TEST_CASE("fuzz checkpoint harness: consistent states pass the limits and are used safely",
          "[fuzz][checkpoint]") {
    // Every shape the first bytes can give, no edits: accepted (checkpoint_input would abort on
    // an entry without a limit or on an unsafe use; a refusal here is caught by reading again).
    int accepted = 0;
    for (int b0 = 0; b0 < 256; b0 += 37)
        for (int b3 = 0; b3 < 32; b3 += 3) {
            const std::uint8_t in[9] = {static_cast<std::uint8_t>(b0 & 0x7f),
                                        17,
                                        6,
                                        static_cast<std::uint8_t>(b3),
                                        0xff,
                                        0x3f,
                                        9,
                                        0x35,
                                        0};
            ck::Bytes bytes(in, 8);
            ck::Shape sh;
            ck::State s = ck::consistent(bytes, sh);
            io::StateWriter w;
            ck::visit(w, s, sh.gear6);
            const io::CheckpointLimits limits = io::run_checkpoint_limits(sh.limits_shape());
            io::StateReader r(w.bytes(), &limits);
            ck::State got;
            INFO("b0 " << b0 << ", b3 " << b3);
            REQUIRE_NOTHROW(ck::visit(r, got, sh.gear6));
            r.finish();
            CHECK(r.unchecked().empty());
            ck::use(got, sh);
            ck::checkpoint_input(in, 8);
            ++accepted;
        }
    CHECK(accepted == 7 * 11);
}

TEST_CASE("fuzz corpus: checkpoint reader inputs", "[fuzz][checkpoint]") {
    std::size_t count = 0;
    for (const char* kind : {"corpus", "regressions"}) {
        const fs::path d = fs::path(GS_SOURCE_DIR) / "tests" / "fuzz" / kind / "checkpoint";
        std::error_code ec;
        if (!fs::is_directory(d, ec)) continue;
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(d))
            if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& p : files) {
            std::ifstream in(p, std::ios::binary);
            const std::string bytes{std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>()};
            INFO(p.string());
            ck::checkpoint_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            ++count;
        }
    }
    CHECK(count >= 5);
}
