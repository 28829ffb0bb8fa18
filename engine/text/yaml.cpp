// YAML loading, node lines and descriptions, dotted-path edits (yaml.hpp), on top of yaml-cpp;
// its parser exceptions become SourceErrors.
#include "engine/text/yaml.hpp"

#include "engine/text/source_error.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

namespace gs::text {

YAML::Node load_yaml(const std::string& text, const std::string& file) {
    try {
        return YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {
        // yaml-cpp's own message for this is "bad file".
        throw SourceError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                          "YAML nested too deep: more than " + std::to_string(kMaxYamlDepth) +
                              " levels of maps and sequences (the most the YAML reader takes)");
    } catch (const YAML::ParserException& e) {
        const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
        std::string what = "YAML syntax error: " + e.msg;
        if (!e.mark.is_null()) what += " (column " + std::to_string(e.mark.column + 1) + ")";
        throw SourceError(file, line, "", what);
    } catch (const YAML::Exception& e) {
        throw SourceError(file, 0, "", std::string("cannot read YAML: ") + e.what());
    }
}

int line_of(const YAML::Node& n, int fallback) {
    const YAML::Mark m = n.Mark();
    return m.is_null() ? fallback : m.line + 1;
}

bool is_plain_scalar(const YAML::Node& n) {
    return n.IsScalar() && n.Tag() != "!";
}

std::string describe(const YAML::Node& n) {
    switch (n.Type()) {
    case YAML::NodeType::Null:
        return "null";
    case YAML::NodeType::Scalar:
        return n.Tag() == "!" ? "the quoted string '" + n.Scalar() + "'" : "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
        return n.size() == 0 ? "an empty sequence" : "a sequence of " + std::to_string(n.size());
    case YAML::NodeType::Map:
        return n.size() == 0 ? "an empty map" : "a map";
    case YAML::NodeType::Undefined:
        break;
    }
    return "nothing";
}

void set_at_path(YAML::Node& root, const std::string& key, const std::string& value, bool quoted) {
    YAML::Node cur = root;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
        if (dot == std::string::npos) {
            YAML::Node v(value);
            if (quoted) v.SetTag("!");
            cur[part] = v;
            return;
        }
        if (!cur[part].IsMap()) cur[part] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[part];
        cur.reset(next);
        start = dot + 1;
    }
}

} // namespace gs::text
