#include "vtr/map/submap_table.hpp"

#include <type_traits>

namespace vtr::map {
namespace {

using Blob = std::span<const std::uint8_t>;

bool isBlob(const SubmapColumn& column) {
  return std::holds_alternative<Blob SubmapRecord::*>(column.field);
}

/// "a, b, c" over the columns that `keep` accepts, each written by `item`.
template <typename Keep, typename Item>
std::string joined(Keep keep, Item item) {
  std::string out;
  for (std::size_t i = 0; i < kSubmapColumns.size(); ++i) {
    if (!keep(kSubmapColumns[i])) continue;
    if (!out.empty()) out += ", ";
    out += item(kSubmapColumns[i], i);
  }
  return out;
}

std::string allColumnNames() {
  return joined([](const SubmapColumn&) { return true; },
                [](const SubmapColumn& c, std::size_t) { return std::string(c.name); });
}

/// Reads column `index` of the row into the field of `column`.
void readColumn(const SqliteStatement& s, int index, const SubmapColumn& column, SubmapRecord& r) {
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, std::int64_t SubmapRecord::*>)
          r.*field = s.columnInt(index);
        else if constexpr (std::is_same_v<F, double SubmapRecord::*>)
          r.*field = s.columnDouble(index);
        else if constexpr (std::is_same_v<F, Blob SubmapRecord::*>)
          r.*field = s.columnBlob(index);
        else
          r.plane_n[field.axis] = s.columnDouble(index);
      },
      column.field);
}

}  // namespace

const char* sqlType(const SubmapColumn& column) {
  if (std::holds_alternative<std::int64_t SubmapRecord::*>(column.field)) return "INTEGER";
  return isBlob(column) ? "BLOB" : "REAL";
}

std::string createSubmapTableSql() {
  std::string sql = "CREATE TABLE submaps (\n";
  for (std::size_t i = 0; i < kSubmapColumns.size(); ++i) {
    const SubmapColumn& c = kSubmapColumns[i];
    sql += std::string("  ") + c.name + " " + sqlType(c) + (i == 0 ? " PRIMARY KEY" : " NOT NULL");
    sql += i + 1 < kSubmapColumns.size() ? ",\n" : "\n);\n";
  }
  return sql;
}

std::string insertSubmapSql() {
  const std::string values =
      joined([](const SubmapColumn&) { return true; },
             [](const SubmapColumn&, std::size_t i) { return "?" + std::to_string(i + 1); });
  return "INSERT INTO submaps (" + allColumnNames() + ") VALUES (" + values + ")";
}

std::string selectSubmapSql() {
  return "SELECT " + allColumnNames() + " FROM submaps WHERE id = ?1";
}

std::string listSubmapsSql() {
  const std::string scalars =
      joined([](const SubmapColumn& c) { return !isBlob(c); },
             [](const SubmapColumn& c, std::size_t) { return std::string(c.name); });
  std::string bytes;
  for (const SubmapColumn& c : kSubmapColumns)
    if (isBlob(c)) bytes += (bytes.empty() ? "length(" : " + length(") + std::string(c.name) + ")";
  return "SELECT " + scalars + ", " + bytes + " FROM submaps ORDER BY id";
}

int submapScalarCount() {
  int n = 0;
  for (const SubmapColumn& c : kSubmapColumns) n += isBlob(c) ? 0 : 1;
  return n;
}

void bindSubmapRecord(SqliteStatement& insert, const SubmapRecord& r) {
  for (std::size_t i = 0; i < kSubmapColumns.size(); ++i) {
    const int index = static_cast<int>(i) + 1;
    std::visit(
        [&](auto field) {
          if constexpr (std::is_same_v<decltype(field), PlaneNormalField>)
            insert.bind(index, r.plane_n[field.axis]);
          else
            insert.bind(index, r.*field);
        },
        kSubmapColumns[i].field);
  }
}

SubmapRecord readSubmapRecord(const SqliteStatement& select) {
  SubmapRecord r;
  for (std::size_t i = 0; i < kSubmapColumns.size(); ++i)
    readColumn(select, static_cast<int>(i), kSubmapColumns[i], r);
  return r;
}

SubmapRecord readSubmapScalars(const SqliteStatement& select) {
  SubmapRecord r;
  int index = 0;
  for (const SubmapColumn& c : kSubmapColumns)
    if (!isBlob(c)) readColumn(select, index++, c, r);
  return r;
}

}  // namespace vtr::map
