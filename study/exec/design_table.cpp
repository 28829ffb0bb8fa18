// design_csv (design_table.hpp).
#include "study/exec/design_table.hpp"

#include "engine/text/csv.hpp"

namespace gs::study {

std::string design_csv(const Sweep& sw, const Expansion& e) {
    std::vector<std::string> head = {"id", "seed", "replica", "block"};
    for (const std::string& k : sw.keys())
        head.push_back(k);
    std::string text = text::csv_row(head);
    for (const DesignRow& r : e.rows) {
        const RunSpec& run = e.runs[r.run];
        std::vector<std::string> row = {run.id, std::to_string(run.seed),
                                        std::to_string(run.replica), r.block};
        for (const auto& kv : run.params)
            row.push_back(RunSpec::display(kv.second));
        text += text::csv_row(row);
    }
    return text;
}

} // namespace gs::study
