// A CSV table given as its columns, each a name and how its cell is printed from a row: the
// header line and the rows come from the one list, so they cannot disagree on the columns or
// their order.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

namespace gs::analysis {

template <class Row>
class CsvTable {
  public:
    struct Column {
        std::string name;
        std::function<std::string(const Row&)> cell;
    };

    CsvTable(std::initializer_list<Column> columns)
        : columns_(columns) {}

    /// The column names, comma-separated (no newline).
    std::string header() const {
        std::string s;
        for (const Column& c : columns_)
            s += (s.empty() ? "" : ",") + c.name;
        return s;
    }
    /// The cells of one row, comma-separated (no newline).
    std::string row(const Row& r) const {
        std::string s;
        for (std::size_t k = 0; k < columns_.size(); ++k) {
            if (k > 0) s += ',';
            s += columns_[k].cell(r);
        }
        return s;
    }
    /// Appends a row to the table's text.
    void add(const Row& r) { rows_ += row(r) + "\n"; }
    /// Header line and the rows added, each line ending in a newline.
    std::string text() const { return header() + "\n" + rows_; }

  private:
    std::vector<Column> columns_;
    std::string rows_;
};

} // namespace gs::analysis
