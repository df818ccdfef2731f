#pragma once
// The putter model file, "format": "putter-model/1" (JSON; every key in docs/PUTTER_MODEL.md).
// Lengths in metres and angles in degrees in the file; SI (m, rad) in PutterModel. Keys the
// format does not know are kept: a document remembers the JSON it was read from, and saving
// merges the model back into it (rows by position, sensors and markers by name), so notes
// and other tools' keys survive a load-edit-save cycle. Key order is kept as well.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/model/putter_model.h"

namespace puttkin::model {

/// The value of the "format" key this code reads and writes.
inline constexpr const char* kPutterModelFormat = "putter-model/1";

/// A model with the JSON text it came from (empty for a model made in code), into which
/// saving merges the model, so that the keys this code does not read survive.
struct PutterModelDocument {
  PutterModel model;
  std::string source;
};

/// Parses a model file's text (through the strict JSON reader, core/io_internal/json_document.h,
/// which keeps the keys the format promises to keep). `fileName` only labels errors. Throws
/// io::ReadError: for a JSON syntax error at its byte offset (0-based), otherwise naming the
/// key, e.g. "rows[4].d_m: expected a number", "rows[4].d_m: number out of range (1e999)",
/// "format: expected 'putter-model/1'",
/// "sensors[1].link: 12 is past the last link (10)". Rotation matrices that are orthonormal
/// to 1e-3 are accepted and replaced by the nearest rotation.
PutterModelDocument parsePutterModel(std::string_view text, const std::string& fileName = {});

/// Reads and parses a model file. Throws io::ReadError (also when the file cannot be read).
PutterModelDocument loadPutterModel(const std::filesystem::path& path);

/// The file text of `document.model` merged into `document.source` (2-space indented, small
/// values on one line, numbers rounded to 10 decimals). Throws std::invalid_argument when the
/// model is not valid (findProblem()).
std::string formatPutterModel(const PutterModelDocument& document);

/// Writes formatPutterModel() to `path` atomically (temporary file, then rename). Throws
/// std::invalid_argument for an invalid model, io::WriteError (a std::runtime_error) when
/// the file cannot be written; the old file is then left as it was.
void savePutterModel(const std::filesystem::path& path, const PutterModelDocument& document);

}  // namespace puttkin::model
