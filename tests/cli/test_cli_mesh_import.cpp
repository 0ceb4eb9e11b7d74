/// Command-line tests of mesh import: `helmwave-cli mesh --hull FILE` and `hydrostatics --hull FILE` run as
/// a user runs them. Each malformed file in tests/data/meshes/bad must end with a non-zero exit and one
/// line "helmwave-cli: error: ..." on stderr naming the file and the fault; the reference box
/// (tests/data/meshes/make_box_files.py) must give identical hydrostatics from STL, OBJ, PLY, OFF, GDF and
/// NEMOH files (V = 1 m^3, B = (0, 0, -0.25) m, waterplane area 2 m^2; exact for the polyhedron).
#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/wait.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path scratch() {
  const auto path = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_cli_mesh_import";
  std::filesystem::create_directories(path);
  return path;
}

/// Runs helmwave-cli with arguments (shell-quoted by the caller where needed).
CliRun runCli(const std::string& arguments) {
  static int counter = 0;
  // The process id keeps the files of tests that ctest runs in parallel processes apart (they all count from
  // 1).
  const auto base = scratch() / ("run" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
  const std::string command = std::string("'") + HELMWAVE_CLI + "' " + arguments + " > '" + base.string() +
                              ".out' 2> '" + base.string() + ".err' < /dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readText(base.string() + ".out");
  run.err = readText(base.string() + ".err");
  return run;
}

std::string mesh(const std::string& name) {
  return "'" + (std::filesystem::path(HELMWAVE_SOURCE_DIR) / "tests" / "data" / "meshes" / name).string() +
         "'";
}

/// Expects a failure: non-zero exit, nothing on stdout, one error line on stderr with every fragment.
void expectCliError(const std::string& arguments, const std::vector<std::string>& fragments) {
  SCOPED_TRACE(arguments);
  const CliRun run = runCli(arguments);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_EQ(run.exitCode, 1) << "helmwave::Error exits with 1; stderr: " << run.err;
  EXPECT_EQ(run.err.rfind("helmwave-cli: error: ", 0), 0u) << "stderr: " << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line; stderr: " << run.err;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(run.err.find(fragment), std::string::npos) << "stderr: " << run.err << "missing: " << fragment;
  }
  EXPECT_TRUE(run.out.empty()) << "stdout: " << run.out;
}

TEST(CliMeshImport, MalformedFilesExitNonZeroWithTheReason) {
  const std::string command = "mesh --hull ";
  expectCliError(command + mesh("bad/does_not_exist.stl"), {"does_not_exist.stl", "no such file"});
  expectCliError(command + mesh("bad/empty.gdf"), {"empty.gdf", "the file is empty"});
  expectCliError(command + mesh("bad/empty.stl"), {"empty.stl", "the file is empty"});
  expectCliError(command + mesh("bad/empty.dat"), {"empty.dat", "the file is empty"});
  expectCliError(command + mesh("bad/garbage.gdf"), {"garbage.gdf", "line 2", "is not a number"});
  expectCliError(command + mesh("bad/garbage.stl"), {"garbage.stl", "cannot be read as a mesh"});
  expectCliError(command + mesh("bad/garbage.obj"), {"garbage.obj"});
  expectCliError(command + mesh("bad/not_nemoh.dat"), {"not_nemoh.dat", "line 1", "'2 ISYM'"});
  expectCliError(command + mesh("bad/not_a_number.gdf"),
                 {"not_a_number.gdf", "line 7", "'abc' is not a number"});
  expectCliError(command + mesh("bad/unknown_format.xyz"), {"unknown_format.xyz", "unknown mesh format"});
  expectCliError(command + mesh("bad/truncated.gdf"), {"truncated.gdf", "line 12", "truncated"});
  expectCliError(command + mesh("bad/huge_npan.gdf"), {"huge_npan.gdf", "NPAN = 1000000000000", "truncated"});
  expectCliError(command + mesh("bad/truncated_vertices.dat"), {"truncated_vertices.dat", "vertex list"});
  expectCliError(command + mesh("bad/truncated_panels.dat"), {"truncated_panels.dat", "panel list"});
  expectCliError(command + mesh("bad/truncated.stl"), {"truncated.stl", "cannot be read as a mesh"});
  expectCliError(command + mesh("bad/truncated_header.ply"),
                 {"truncated_header.ply", "PLY header is incomplete"});
  expectCliError(command + mesh("bad/bad_header.ply"),
                 {"bad_header.ply", "line 10", "not a valid PLY header line"});
  expectCliError(command + mesh("bad/mutated_body.ply"),
                 {"mutated_body.ply", "line 19", "face 1 has 0 corners"});
  expectCliError(command + mesh("bad/bad_flags.gdf"), {"bad_flags.gdf", "line 3", "ISX = 2"});
  expectCliError(command + mesh("bad/nonfinite.gdf"), {"nonfinite.gdf", "line 6", "non-finite coordinate"});
  expectCliError(command + mesh("bad/nonfinite.dat"), {"nonfinite.dat", "line 6", "non-finite coordinate"});
  expectCliError(command + mesh("bad/nonfinite.stl"), {"nonfinite.stl", "non-finite coordinate"});
  expectCliError(command + mesh("bad/degenerate.gdf"),
                 {"degenerate.gdf", "line 6 (panel 2)", "degenerate panel"});
  expectCliError(command + mesh("bad/degenerate.dat"),
                 {"degenerate.dat", "line 18 (panel 5)", "degenerate panel"});
  expectCliError(command + mesh("bad/unknown_vertex.dat"), {"unknown_vertex.dat", "line 17", "vertex 99"});
  expectCliError(command + mesh("box_open_top.obj"), {"box_open_top.obj", "open", "a closed hull is needed"});
  expectCliError(command + mesh("bad/half_without_symmetry.gdf"),
                 {"half_without_symmetry.gdf", "open edges below the waterline"});
  expectCliError(command + mesh("bad/nonmanifold.obj"), {"nonmanifold.obj", "non-manifold"});
  expectCliError(command + mesh("bad"), {"is a directory"});
}

TEST(CliMeshImport, SameBoxFromEveryFormatGivesIdenticalHydrostatics) {
  for (const std::string name : {"box.stl", "box_binary.stl", "box.obj", "box.ply", "box_binary_le.ply",
                                 "box_binary_be.ply", "box.off", "box.gdf", "box.dat"}) {
    SCOPED_TRACE(name);
    const CliRun run = runCli("hydrostatics --hull " + mesh(name) + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json result = nlohmann::json::parse(run.out);
    EXPECT_NEAR(result.at("volume_m3").get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(result.at("waterplane_area_m2").get<double>(), 2.0, 1e-12);
    const auto centre = result.at("center_of_buoyancy_m").get<std::vector<double>>();
    ASSERT_EQ(centre.size(), 3u);
    EXPECT_NEAR(centre[0], 0.0, 1e-12);
    EXPECT_NEAR(centre[1], 0.0, 1e-12);
    EXPECT_NEAR(centre[2], -0.25, 1e-12);
    EXPECT_NEAR(result.at("bmt_m").get<double>(), 1.0 / 6.0, 1e-12);
  }
}

TEST(CliMeshImport, MeshCommandReportsAndExportsAnImportedFile) {
  const auto out = scratch() / "box_export.gdf";
  std::filesystem::remove(out);
  // The defaults add the automatic waterline strip (2 % of the 0.5 m draught) on the 8 waterline panels.
  const CliRun automatic = runCli("mesh --hull " + mesh("box.dat") + " --json");
  ASSERT_EQ(automatic.exitCode, 0) << automatic.err;
  const nlohmann::json withStrip = nlohmann::json::parse(automatic.out);
  EXPECT_EQ(withStrip.at("panels").get<int>(), 12 + 8);
  EXPECT_NE(withStrip.at("notes").dump().find("waterline strip of 0.01 m (automatic"), std::string::npos)
      << withStrip.at("notes").dump();
  const CliRun run = runCli("mesh --hull " + mesh("box.dat") + " --waterline-row-depth 0 --out '" +
                            out.string() + "' --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_EQ(result.at("panels").get<int>(), 12);
  EXPECT_EQ(result.at("vertices").get<int>(), 17);
  EXPECT_NEAR(result.at("wetted_area_m2").get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(result.at("waterline_length_m").get<double>(), 6.0, 1e-12);
  ASSERT_TRUE(std::filesystem::exists(out));
  // The export reads back as the same wetted surface.
  const CliRun again = runCli("hydrostatics --hull '" + out.string() + "' --json");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NEAR(nlohmann::json::parse(again.out).at("volume_m3").get<double>(), 1.0, 1e-12);
}

TEST(CliMeshImport, ReorientationIsReported) {
  const CliRun run = runCli("mesh --hull " + mesh("box_flipped.obj"));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE((run.out + run.err).find("normals of 3 of 6 panels flipped to point out of the body"),
            std::string::npos)
      << "stdout: " << run.out << "\nstderr: " << run.err;
}

TEST(CliMeshImport, PatchBuiltMeshesLoadAndWhatCannotBeUsedIsNamed) {
  // tests/data/meshes/make_seam_files.py: the reference box (V = 1 m^3) with T-junctions and round-off (GDF),
  // cracks (NEMOH), one vertex set per triangle (CAD STL); tests/io/test_patch_meshes.cpp checks the rest.
  for (const auto& [name, tolerance] :
       {std::pair{"seams/box_tjunctions.gdf", 1e-5}, std::pair{"seams/box_cracks.dat", 2e-4},
        std::pair{"seams/cad_box.stl", 1e-7}}) {
    SCOPED_TRACE(name);
    const CliRun run = runCli("hydrostatics --hull " + mesh(name) + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NEAR(nlohmann::json::parse(run.out).at("volume_m3").get<double>(), 1.0, tolerance);
  }
  expectCliError("mesh --hull " + mesh("seams/box_hole.gdf"),
                 {"box_hole.gdf", "a hole, not a seam", "line 9"});
  expectCliError("mesh --hull " + mesh("seams/higher_order.gdf"),
                 {"higher_order.gdf, line 4", "IGDEF = -11", "not supported"});
}

TEST(CliMeshImport, ImplausibleLoadingIsWarnedAboutButNotRefused) {
  // The box (beam 1 m, draught 0.5 m, KB 0.25 m, BMt 1/6 m): --kg -1 is below the keel and gives
  // GMt = 0.25 + 1/6 + 1 = 1.417 m, larger than the beam.
  const CliRun run = runCli("hydrostatics --hull " + mesh("box.gdf") + " --kg -1 --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NEAR(nlohmann::json::parse(run.out).at("gmt_m").get<double>(), 0.25 + 1.0 / 6.0 + 1.0, 1e-12);
  EXPECT_NE(run.err.find("helmwave-cli: warning: --kg -1 m is below the keel"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("GMt = 1.417 m with --kg -1 m is larger than the beam 1 m"), std::string::npos)
      << run.err;
  // A plausible KG (0.4 m: GMt = 0.0167 m) warns about nothing.
  const CliRun fine = runCli("hydrostatics --hull " + mesh("box.gdf") + " --kg 0.4 --json");
  ASSERT_EQ(fine.exitCode, 0) << fine.err;
  EXPECT_TRUE(fine.err.empty()) << fine.err;
}

}  // namespace
