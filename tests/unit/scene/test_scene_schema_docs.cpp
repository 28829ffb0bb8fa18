// The key table's meaning of material.tangential (engine/scene/scene_schema.cpp) is built from
// the registry's choices: every accepted value is named once, in the order the table lists the
// accepted values, so a choice added to contact::TangentialChoices cannot be left undescribed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "engine/scene/scene_schema.hpp"

using namespace gs::engine;

TEST_CASE("scene schema: material.tangential's meaning names every choice in the table's order",
          "[scene]") {
    const schema::Schema& s = schema::schema();
    const auto e = std::find_if(s.entries.begin(), s.entries.end(), [](const schema::Entry& x) {
        return x.path == "material.tangential";
    });
    REQUIRE(e != s.entries.end());
    const auto d = std::find_if(s.docs.begin(), s.docs.end(), [](const schema::KeyDoc& x) {
        return x.path == "material.tangential";
    });
    REQUIRE(d != s.docs.end());
    const std::string meaning(d->meaning);
    CHECK(d->unit.empty());
    CHECK(meaning.rfind("tangential force law: Haff-Werner (`haff_werner`), ", 0) == 0);
    REQUIRE(e->choices.size() >= 6);
    std::size_t at = 0;
    for (const schema::Choice& c : e->choices) {
        const std::string tag = "(`" + std::string(c.name) + "`";
        const std::size_t p = meaning.find(tag);
        INFO(c.name);
        REQUIRE(p != std::string::npos);
        CHECK(p >= at);
        CHECK(meaning.find(tag, p + 1) == std::string::npos);
        at = p;
    }
    CHECK(meaning.find("the Hertz-Mindlin spring (`mindlin`, docs/contact-laws.md), or no "
                       "tangential force (`none`)") != std::string::npos);
}
