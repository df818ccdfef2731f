#include "core/common/units.h"
#include "core/io/putter_model_json.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/io/read_error.h"
#include "tests/test_support.h"

namespace puttkin::model {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const fs::path kBladePutterFile = test::bundledPutterModelFile();

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Models equal up to the rounding of the file (10 decimals).
void expectSameModel(const PutterModel& actual, const PutterModel& expected) {
  constexpr double kTolerance = 1e-9;
  EXPECT_EQ(actual.name, expected.name);
  ASSERT_EQ(actual.rows.size(), expected.rows.size());
  for (std::size_t i = 0; i < actual.rows.size(); ++i) {
    for (DhParameter parameter : kDhParameters) {
      EXPECT_NEAR(actual.rows[i].values[parameter], expected.rows[i].values[parameter], kTolerance)
          << "row " << i << " " << toString(parameter);
    }
    EXPECT_EQ(actual.rows[i].revolute, expected.rows[i].revolute) << "row " << i;
    EXPECT_EQ(actual.rows[i].free, expected.rows[i].free) << "row " << i;
    EXPECT_EQ(actual.rows[i].label, expected.rows[i].label) << "row " << i;
  }
  ASSERT_EQ(actual.sensors.size(), expected.sensors.size());
  for (std::size_t i = 0; i < actual.sensors.size(); ++i) {
    EXPECT_EQ(actual.sensors[i].name, expected.sensors[i].name);
    EXPECT_EQ(actual.sensors[i].link, expected.sensors[i].link);
    EXPECT_TRUE(actual.sensors[i].position_m.isApprox(expected.sensors[i].position_m, kTolerance));
    EXPECT_TRUE(actual.sensors[i].rotationSensorToLink.isApprox(
        expected.sensors[i].rotationSensorToLink, kTolerance));
  }
  ASSERT_EQ(actual.markers.size(), expected.markers.size());
  for (std::size_t i = 0; i < actual.markers.size(); ++i) {
    EXPECT_EQ(actual.markers[i].name, expected.markers[i].name);
    EXPECT_EQ(actual.markers[i].link, expected.markers[i].link);
    EXPECT_LT((actual.markers[i].position_m - expected.markers[i].position_m).norm(), kTolerance);
  }
}

TEST(PutterModelJson, ReadsDegreesAndMetresIntoSiUnits) {
  const PutterModel model = loadPutterModel(kBladePutterFile).model;
  EXPECT_EQ(model.name, "blade putter (nominal, hand-measured)");
  EXPECT_NEAR(model.rows[4].values.alpha_rad, 20.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(model.rows[4].values.d_m, -0.520, 1e-15);
  EXPECT_TRUE(model.rows[0].revolute);
  EXPECT_FALSE(model.rows[3].revolute) << "revolute defaults to false";
  EXPECT_TRUE(model.rows[4].isFree(DhParameter::Theta));
  EXPECT_FALSE(model.rows[4].isFree(DhParameter::A));
  EXPECT_EQ(model.sensors[1].link, 10u);
}

TEST(PutterModelJson, RoundTripKeepsTheModelAndEveryUnknownKey) {
  Json edited = Json::parse(contentOf(kBladePutterFile));
  edited["vendor"] = {{"tool", "other"}, {"version", 3}};
  edited["rows"][4]["measured_by"] = "tape";
  edited["sensors"][0]["serial"] = "00B4";
  edited["markers"][9]["colour"] = "red";
  PutterModelDocument document = parsePutterModel(edited.dump(2), "edited.json");

  // Change the model the way a calibration would, and reorder the markers.
  document.model.rows[4].values.d_m = -0.5234;
  std::swap(document.model.markers[8], document.model.markers[9]);
  const std::string saved = formatPutterModel(document);
  const PutterModelDocument reread = parsePutterModel(saved, "saved.json");
  expectSameModel(reread.model, document.model);

  const Json source = Json::parse(reread.source);
  EXPECT_EQ(source["vendor"]["version"], 3);
  EXPECT_EQ(source["rows"][4]["measured_by"], "tape");
  EXPECT_EQ(source["sensors"][0]["serial"], "00B4");
  EXPECT_EQ(source["markers"][8]["colour"], "red") << "unknown keys follow the marker's name";
  EXPECT_EQ(source["notes"], edited["notes"]);
  EXPECT_EQ(source.begin().key(), "format") << "key order is kept";
  EXPECT_NE(saved.find("\"d_m\": -0.5234"), std::string::npos) << saved;
  // Saving what was read changes nothing.
  EXPECT_EQ(formatPutterModel(reread), saved);
}

TEST(PutterModelJson, AModelMadeInCodeIsSavedAndLoadedAtomically) {
  const fs::path folder =
      fs::temp_directory_path() / ("puttkin_model_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  PutterModelDocument document;
  document.model = loadPutterModel(kBladePutterFile).model;
  const fs::path target = folder / "putter.json";
  savePutterModel(target, document);
  expectSameModel(loadPutterModel(target).model, document.model);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1)
      << "no temporary file is left behind";
  EXPECT_THROW(savePutterModel(folder / "missing" / "putter.json", document), std::runtime_error);
  fs::remove_all(folder);
}

TEST(PutterModelJson, RefusesToSaveAnInvalidModel) {
  PutterModelDocument document;
  document.model = loadPutterModel(kBladePutterFile).model;
  document.model.markers[0].link = 11;
  EXPECT_THROW(formatPutterModel(document), std::invalid_argument);
}

TEST(PutterModelJson, HandWrittenRotationsAreMadeExact) {
  Json edited = Json::parse(contentOf(kBladePutterFile));
  edited["sensors"][1]["rotation_sensor_to_link"] = {
      {0.9397, -0.342, 0}, {0.342, 0.9397, 0}, {0, 0, 1}};  // Rz(20 deg) to 4 decimals
  const Eigen::Matrix3d rotation =
      parsePutterModel(edited.dump()).model.sensors[1].rotationSensorToLink;
  EXPECT_TRUE((rotation.transpose() * rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(rotation(0, 0), std::cos(20.0 * kDegToRad), 1e-4);
}

struct MalformedCase {
  const char* description;
  std::function<void(Json&)> spoil;
  const char* expectedReason;  ///< the reason starts with this
};

TEST(PutterModelJson, MalformedModelsNameTheKey) {
  const std::vector<MalformedCase> cases = {
      {"missing key", [](Json& j) { j["rows"][4].erase("d_m"); }, "rows[4].d_m: missing"},
      {"wrong type", [](Json& j) { j["rows"][4]["d_m"] = "0.52"; },
       "rows[4].d_m: expected a number"},
      {"bad link index", [](Json& j) { j["sensors"][1]["link"] = 12; },
       "sensors[1].link: 12 is past the last link (10)"},
      {"negative link", [](Json& j) { j["markers"][0]["link"] = -1; },
       "markers[0].link: expected a link index"},
      {"fractional link", [](Json& j) { j["markers"][2]["link"] = 2.5; },
       "markers[2].link: expected a link index"},
      {"wrong format string", [](Json& j) { j["format"] = "putter-model/2"; },
       "format: expected 'putter-model/1', found \"putter-model/2\""},
      {"no format", [](Json& j) { j.erase("format"); }, "format: missing"},
      {"rows not an array",
       [](Json& j) {
         j["rows"] = {{"d_m", 1}};
       },
       "rows: expected an array"},
      {"row not an object", [](Json& j) { j["rows"][2] = 3; }, "rows[2]: expected an object"},
      {"unknown free parameter",
       [](Json& j) {
         j["rows"][3]["free"] = {"d", "length"};
       },
       "rows[3].free[1]: unknown parameter 'length'"},
      {"revolute not a boolean", [](Json& j) { j["rows"][0]["revolute"] = 1; },
       "rows[0].revolute: expected true or false"},
      {"short position",
       [](Json& j) {
         j["markers"][5]["position_m"] = {0.1, 0.2};
       },
       "markers[5].position_m: expected an array of 3 numbers"},
      {"text in a position", [](Json& j) { j["markers"][5]["position_m"][1] = "x"; },
       "markers[5].position_m[1]: expected a number"},
      {"not a rotation", [](Json& j) { j["sensors"][0]["rotation_sensor_to_link"][2][2] = 2; },
       "sensors[0].rotation_sensor_to_link: not a rotation matrix"},
      {"a reflection", [](Json& j) { j["sensors"][0]["rotation_sensor_to_link"][0][1] = -1; },
       "sensors[0].rotation_sensor_to_link: not a rotation matrix"},
      {"missing sensor name", [](Json& j) { j["sensors"][1].erase("name"); },
       "sensors[1].name: missing"},
      {"duplicate marker", [](Json& j) { j["markers"][1]["name"] = "grip_top"; },
       "markers[1].name: 'grip_top' is used twice"},
      {"subject prefix in a name", [](Json& j) { j["markers"][4]["name"] = "Putter:toe"; },
       "markers[4].name: 'Putter:toe' must not contain ':'"},
      {"no rows", [](Json& j) { j["rows"] = Json::array(); }, "rows: the model has no rows"},
      {"not an object", [](Json& j) { j = Json::array(); }, "(top level): expected a JSON object"},
  };
  const Json good = Json::parse(contentOf(kBladePutterFile));
  for (const MalformedCase& test : cases) {
    Json spoilt = good;
    test.spoil(spoilt);
    try {
      parsePutterModel(spoilt.dump(2), "bad.json");
      ADD_FAILURE() << test.description << ": no error";
    } catch (const io::ReadError& error) {
      EXPECT_EQ(error.reason().rfind(test.expectedReason, 0), 0u)
          << test.description << ": " << error.reason();
      EXPECT_EQ(error.file(), "bad.json");
    }
  }
}

TEST(PutterModelJson, SyntaxErrorsGiveTheByteOffset) {
  try {
    parsePutterModel("{\"format\": oops}", "bad.json");
    FAIL() << "no error";
  } catch (const io::ReadError& error) {
    EXPECT_EQ(error.byteOffset(), 11u) << "the 'o' of oops, counted from 0";
    EXPECT_NE(error.reason().find("parse error"), std::string::npos) << error.reason();
  }
  const std::string text = contentOf(kBladePutterFile);
  const std::string truncated = text.substr(0, text.size() / 2);
  try {
    parsePutterModel(truncated);
    FAIL() << "no error";
  } catch (const io::ReadError& error) {
    EXPECT_LE(error.byteOffset(), truncated.size());
    EXPECT_GT(error.byteOffset(), truncated.size() - 100);
  }
  EXPECT_THROW(parsePutterModel("{\"format\": 1e999}"), io::ReadError);
  EXPECT_THROW(parsePutterModel(""), io::ReadError);
}

TEST(PutterModelJson, ANumberBeyondTheDoublesNamesTheFileAndTheKey) {
  std::string text = contentOf(kBladePutterFile);
  const std::string key = "\"d_m\": ";
  const std::size_t at = text.find(key, text.find("\"rows\""));
  ASSERT_NE(at, std::string::npos);
  const std::size_t valueEnd = text.find_first_of(",}", at + key.size());
  text.replace(at + key.size(), valueEnd - at - key.size(), "1e999");
  try {
    parsePutterModel(text, "model.json");
    FAIL() << "no error";
  } catch (const io::ReadError& error) {
    EXPECT_EQ(error.file(), "model.json");
    EXPECT_EQ(error.reason(), "rows[0].d_m: number out of range (1e999)");
  }
}

TEST(PutterModelJson, AnOverflowInsideAMatrixNamesItsRowAndColumn) {
  std::string text = contentOf(kBladePutterFile);
  const std::string key = "\"rotation_sensor_to_link\": ";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  // The second row's second entry of the first sensor's matrix.
  std::size_t entry = text.find('[', text.find('[', text.find('[', at) + 1) + 1);
  entry = text.find(',', entry) + 1;
  const std::size_t entryEnd = text.find_first_of(",]", entry);
  text.replace(entry, entryEnd - entry, " 1e999");
  const io::ReadError error = test::readErrorOf([&] { parsePutterModel(text, "model.json"); });
  EXPECT_EQ(error.file(), "model.json");
  EXPECT_EQ(error.reason(),
            "sensors[0].rotation_sensor_to_link[1][1]: number out of range (1e999)");
}

TEST(PutterModelJson, AMissingFileIsAReadError) {
  EXPECT_THROW(loadPutterModel("/nonexistent/putter.json"), io::ReadError);
}

}  // namespace
}  // namespace puttkin::model
