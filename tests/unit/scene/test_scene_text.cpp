// The readable scene text (to_scene_text): shortest round-trip decimals, the same scene when parsed
// back, and run ids that do not depend on which form a scene was stored in.
#include <catch2/catch.hpp>

#include <string>

#include "engine/core/version.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "study/sweep/sweep.hpp"

using namespace gs::engine;
using Catch::Matchers::Contains;

TEST_CASE("scene text: shortest decimals, the same scene and the same id as the canonical form",
          "[scene]") {
    const Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/studies/scenes/paper.yaml");
    const std::string canonical = to_canonical_yaml(s), text = to_scene_text(s);
    // The id form keeps "%.17g" (0.6 is 0.59999999999999998 there); the readable form does not.
    CHECK_THAT(canonical, Contains("min: 0.59999999999999998"));
    CHECK_THAT(text, Contains("    min: 0.6\n"));
    CHECK_THAT(text, Contains("  dt: 3e-05\n"));
    CHECK(text.find("0.5999999") == std::string::npos);
    // Parsed back, both forms are the same scene: equal canonical texts, so equal run ids.
    const Scene back = parse_scene(text, "text.yaml");
    CHECK(to_canonical_yaml(back) == canonical);
    CHECK(to_scene_text(back) == text);
    CHECK(gs::study::run_id(to_canonical_yaml(back), build::model_version) ==
          gs::study::run_id(canonical, build::model_version));
}
