// Inputs that broke a reader or the config parser under the fuzzers (tests/fuzz, scripts/fuzz.sh),
// each shrunk to what triggers it. Every one must now end in a one-line InputError.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "core/io/input_error.h"
#include "core/io/tet_mesh_reader.h"
#include "experiments/config/mesh_config.h"
#include "test_support.h"

using namespace advol;

namespace {

// The message of the InputError that `read` throws ("" if it throws none).
template <class Read>
std::string input_error_of(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string vtu_with_cells(const std::string& connectivity, const std::string& offsets, const std::string& types) {
  return "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"5\" NumberOfCells=\"3\">"
         "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1 1 1 1</DataArray></Points>"
         "<Cells><DataArray Name=\"connectivity\" format=\"ascii\">" + connectivity + "</DataArray>"
         "<DataArray Name=\"offsets\" format=\"ascii\">" + offsets + "</DataArray>"
         "<DataArray Name=\"types\" format=\"ascii\">" + types + "</DataArray></Cells>"
         "</Piece></UnstructuredGrid></VTKFile>";
}

}  // namespace

TEST_CASE("fuzz_config: a number beyond a double in a config is invalid JSON, not an internal error", "[fuzz-regression]") {
  // nlohmann throws out_of_range (406), not parse_error, for such a number; it used to escape as exit 1.
  const std::string text = R"({"advance": {"speed_factor": 7}, "limits": {"max_tets": 184467440731e400}})";
  const std::string message = input_error_of([&] { parse_json_text("c.json", text); });
  CHECK(message.find("c.json: invalid JSON") == 0);
  CHECK(message.find("number overflow") != std::string::npos);

  // The same through the tool, in a file and in --set.
  test::TempDir dir;
  const std::string config = dir.file("c.json");
  std::ofstream(config) << text;
  const std::string surface = "'" + test::source_path("data/blob.obj") + "' -o '" + dir.file("x.mesh") + "'";
  CHECK(test::run_advol("mesh " + surface + " --config '" + config + "'", dir.file("a.txt")) == 2);
  CHECK(test::slurp(dir.file("a.txt")).find("invalid JSON") != std::string::npos);
  CHECK(test::run_advol("mesh " + surface + " --set limits.timeout_seconds=1e400", dir.file("b.txt")) == 2);
  CHECK(test::slurp(dir.file("b.txt")).find("limits.timeout_seconds: expected a number") != std::string::npos);
}

TEST_CASE("fuzz_tet_vtu: offsets and types beyond any integer are refused before they are cast", "[fuzz-regression]") {
  // A 47-digit offset was cast to long long (undefined behaviour, found by UBSan under the fuzzer).
  const std::string huge_offset = input_error_of([] {
    read_tet_mesh_from_bytes("f.vtu", vtu_with_cells("0 1 2 3 1 2 3 4 0 1", "44444444444444444444444444444444444444444444444 8 10", "10 10 3"));
  });
  CHECK(huge_offset.find("f.vtu: line 1: offsets are not increasing integers up to the last one (cell 0)") == 0);
  const std::string huge_type = input_error_of([] {
    read_tet_mesh_from_bytes("f.vtu", vtu_with_cells("0 1 2 3 1 2 3 4 0 1", "4 8 10", "10 1e300 3"));
  });
  CHECK(huge_type.find("cell 1 has type 1e+300, not a VTK cell type") != std::string::npos);
  // Found while fixing the above: an offset past the last one used to index beyond the connectivity
  // array (it holds only as many values as the last offset says).
  const std::string past_end = input_error_of([] {
    read_tet_mesh_from_bytes("f.vtu", vtu_with_cells("0 1", "4 8 2", "10 3 3"));
  });
  CHECK(past_end.find("offsets are not increasing integers up to the last one (cell 0)") != std::string::npos);
}
