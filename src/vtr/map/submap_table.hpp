#pragma once
// The `submaps` table of the store (docs/map-format.md), spelled once: kSubmapColumns lists
// every column with the SubmapRecord field it holds, and the CREATE TABLE, INSERT and
// SELECT statements, the binding of a record and the reading of a row are all built from
// it. The SQL type follows the field (int64 -> INTEGER, double -> REAL, bytes -> BLOB).
// Internal to MapStore. Changing the list changes the file format: bump kMapFormatVersion.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "vtr/map/sqlite_db.hpp"
#include "vtr/map/submap_codec.hpp"

namespace vtr::map {

/// Component `axis` (0, 1, 2) of SubmapRecord::plane_n.
struct PlaneNormalField {
  int axis = 0;
};

using SubmapField = std::variant<std::int64_t SubmapRecord::*, double SubmapRecord::*,
                                 std::span<const std::uint8_t> SubmapRecord::*, PlaneNormalField>;

/// One column of the submaps table and the record field it stores.
struct SubmapColumn {
  const char* name;
  SubmapField field;
};

/// The columns in table order; the first, id, is the INTEGER PRIMARY KEY (the rowid).
inline constexpr std::array<SubmapColumn, 18> kSubmapColumns{{
    {"id", &SubmapRecord::id},
    {"path_length_m", &SubmapRecord::path_length_m},
    {"pose_count", &SubmapRecord::pose_count},
    {"landmark_count", &SubmapRecord::landmark_count},
    {"descriptor_bytes", &SubmapRecord::descriptor_bytes},
    {"plane_method", &SubmapRecord::plane_method},
    {"plane_nx", PlaneNormalField{0}},
    {"plane_ny", PlaneNormalField{1}},
    {"plane_nz", PlaneNormalField{2}},
    {"plane_b", &SubmapRecord::plane_b},
    {"plane_weighted", &SubmapRecord::plane_weighted},
    {"plane_weight_sum", &SubmapRecord::plane_weight_sum},
    {"T_m_p", &SubmapRecord::T_m_p},
    {"T_o_m", &SubmapRecord::T_o_m},
    {"poses", &SubmapRecord::poses},
    {"landmark_positions", &SubmapRecord::positions},
    {"landmark_descriptors", &SubmapRecord::descriptors},
    {"landmark_observations", &SubmapRecord::observations},
}};

/// "INTEGER", "REAL" or "BLOB".
const char* sqlType(const SubmapColumn& column);

/// CREATE TABLE submaps (...): id INTEGER PRIMARY KEY, every other column NOT NULL.
std::string createSubmapTableSql();
/// INSERT INTO submaps (all columns) VALUES (?1, ..., ?18); bind with bindSubmapRecord().
std::string insertSubmapSql();
/// SELECT all columns FROM submaps WHERE id = ?1; read the row with readSubmapRecord().
std::string selectSubmapSql();
/// SELECT the non-BLOB columns and the summed BLOB sizes of every submap, by id; read a row
/// with readSubmapScalars() and column submapScalarCount() for the bytes.
std::string listSubmapsSql();
/// Number of non-BLOB columns.
int submapScalarCount();

void bindSubmapRecord(SqliteStatement& insert, const SubmapRecord& record);
/// The record of the current row of a selectSubmapSql() statement (BLOB spans point into
/// the statement's row: valid until it steps or resets).
SubmapRecord readSubmapRecord(const SqliteStatement& select);
/// The scalar fields of the current row of a listSubmapsSql() statement (BLOBs left empty).
SubmapRecord readSubmapScalars(const SqliteStatement& select);

}  // namespace vtr::map
