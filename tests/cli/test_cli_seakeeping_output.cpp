// helmwave-cli seakeeping --out / --figures: the ParaView files (.vtp per saved instant, .pvd) checked on
// their values against the incident wave, the figures rendered with DISPLAY unset, and the memory and time
// estimate made before assembly (printed, in --json, within a factor 1.5 of the measured peak, and a run
// that does not fit refused at once).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_runner.hpp"

namespace {

using helmwave::testing::CliRun;
using helmwave::testing::runCli;

std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The values of the ASCII DataArray called name in a .vtp written by core/io (empty when absent).
std::vector<double> dataArray(const std::string& vtp, const std::string& name) {
  const std::size_t tag = vtp.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) {
    return {};
  }
  const std::size_t begin = vtp.find('>', tag) + 1;
  const std::size_t end = vtp.find("</DataArray>", begin);
  std::istringstream values(vtp.substr(begin, end - begin));
  std::vector<double> result;
  for (double value = 0.0; values >> value;) {
    result.push_back(value);
  }
  return result;
}

long long polyCount(const std::string& vtp) {
  std::smatch match;
  return std::regex_search(vtp, match, std::regex("NumberOfPolys=\"([0-9]+)\"")) ? std::stoll(match[1]) : -1;
}

/// Runs `helmwave-cli arguments` (DISPLAY unset, stdout and stderr into output) as one child process and
/// returns its peak resident size [bytes] from wait4 (that child only, whatever ran before); -1 on failure.
double runMeasuringPeak(const std::string& arguments, const std::filesystem::path& output, int& exitCode) {
  const std::string command = "exec env -u DISPLAY " + std::string(HELMWAVE_CLI) + " " + arguments + " > " +
                              output.string() + " 2>&1 < /dev/null";
  const pid_t child = fork();
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (child < 0 || wait4(child, &status, 0, &usage) != child) {
    return -1.0;
  }
  exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return 1024.0 * static_cast<double>(usage.ru_maxrss);
}

constexpr double kGravity = 9.80665;
constexpr double kRho = 1025.0;

/// MacCamy & Fuchs (1954): the total first-order potential around a bottomless vertical cylinder of radius a
/// in deep water, per unit incident elevation and divided by e^{kz}, at (x, y) for a wave travelling towards
/// -x, in the project's time factor Re{Q e^{i omega t}} (incident e^{i k x}): sum_m eps_m i^m (J_m(kr) -
/// J_m'(ka) / H_m'(ka) H_m(kr)) cos(m theta), theta from the direction of travel, conjugated.
std::complex<double> macCamyFuchs(double k, double a, double x, double y) {
  const auto derivative = [](double (*f)(double, double), int m, double z) {
    return m == 0 ? -f(1.0, z) : 0.5 * (f(m - 1.0, z) - f(m + 1.0, z));
  };
  const auto besselJ = [](double m, double z) { return std::cyl_bessel_j(m, z); };
  const auto besselY = [](double m, double z) { return std::cyl_neumann(m, z); };
  const double r = std::hypot(x, y);
  const double theta = std::atan2(y, x) - M_PI;
  std::complex<double> sum = 0.0;
  for (int m = 0; m < 40; ++m) {
    const std::complex<double> hankel(besselJ(m, k * r), besselY(m, k * r));
    const std::complex<double> hankelSlope(derivative(besselJ, m, k * a), derivative(besselY, m, k * a));
    sum += (m == 0 ? 1.0 : 2.0) * std::pow(std::complex<double>(0.0, 1.0), m) *
           (besselJ(m, k * r) - derivative(besselJ, m, k * a) / hankelSlope * hankel) * std::cos(m * theta);
  }
  return std::conj(sum);
}

}  // namespace

// A fixed vertical cylinder (r 0.5 m, draught 3 m) at zero speed in head seas of 10 m wave length (k a =
// 0.31, k T = 1.9) against MacCamy & Fuchs (1954) for the bottomless cylinder. Upstream (x 4-12 m inside the
// beach start, |y| < 1.5 m) the incident and the reflected wave make a standing pattern of |zeta_1| / zeta_a
// 0.89-1.08; the first harmonic of the saved elevation must follow it within 2 % in amplitude and 2 deg in
// phase (measured: within 0.6 % and 0.4 deg), so that the incident wave alone (|zeta| = zeta_a) or a wrong
// phase reference of the snapshots fails. On the side panels (y about +r, z -1 to -2.7 m) the pressure
// amplitude must be MacCamy-Fuchs' rho g zeta_a e^{kz} |...| within 3 % (measured 0.1-1.3 %; the plain
// Froude-Krylov value is up to 5 % off there). The files: one hull and one free-surface .vtp per saved
// instant with one cell per panel and its scalar array; the .pvd lists both parts at every instant (the times
// of hull_pressure.csv); the four figures exist, rendered with DISPLAY unset.
TEST(CliSeakeepingOutput, FixedCylinderFieldsMatchMacCamyFuchs) {
  const auto directory = helmwave::testing::scratchDirectoryFor("seakeeping_output");
  const auto out = directory / "out";
  const auto figures = directory / "figures";
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(figures);
  const double amplitude = 0.05;
  const double waveLength = 10.0;
  const double radius = 0.5;
  const CliRun r =
      runCli("seakeeping --hull cylinder:r=0.5,draft=3 --panels 300 --heading 180 --wave-length " +
             std::to_string(waveLength) + " --amplitude " + std::to_string(amplitude) +
             " --dofs none --periods 10 --json --out " + out.string() + " --figures " + figures.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  const long long hullPanels = json["hull_panels"].get<long long>();
  const long long surfacePanels = json["free_surface_panels"].get<long long>();
  EXPECT_GT(json["estimated_memory_bytes"].get<double>(), 0.0);
  EXPECT_GT(json["estimated_seconds"].get<double>(), 0.0);

  // The .pvd lists both parts at every saved instant; every file it names exists with the right cells.
  const std::string pvd = readText(out / "seakeeping.pvd");
  std::vector<double> csvTimes;
  {
    std::ifstream csv(out / "hull_pressure.csv");
    for (std::string line; std::getline(csv, line);) {
      if (!line.empty() && line[0] != '#') {
        csvTimes.push_back(std::stod(line.substr(0, line.find(','))));
      }
    }
  }
  ASSERT_GE(csvTimes.size(), 8U);
  const std::regex dataSet("<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([01])\" file=\"([^\"]+)\"/>");
  std::size_t listed = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataSet); it != std::sregex_iterator(); ++it) {
    const std::size_t instant = listed / 2;
    ASSERT_LT(instant, csvTimes.size());
    EXPECT_NEAR(std::stod((*it)[1]), csvTimes[instant], 1e-6) << (*it)[3];
    const bool hullPart = (*it)[2] == "0";
    const std::string vtp = readText(out / (*it)[3].str());
    EXPECT_EQ(polyCount(vtp), hullPart ? hullPanels : surfacePanels) << (*it)[3];
    EXPECT_EQ(static_cast<long long>(dataArray(vtp, hullPart ? "dynamic_pressure_Pa" : "elevation_m").size()),
              hullPart ? hullPanels : surfacePanels)
        << (*it)[3];
    ++listed;
  }
  EXPECT_EQ(listed, 2 * csvTimes.size());

  const double k = 2.0 * M_PI / waveLength;
  const std::string surface = readText(out / "free_surface_harmonic.vtp");
  const std::vector<double> centroids = dataArray(surface, "panel_centroid_m");
  const std::vector<double> elevation = dataArray(surface, "elevation_amplitude_m");
  const std::vector<double> phase = dataArray(surface, "elevation_phase_deg");
  ASSERT_EQ(static_cast<long long>(elevation.size()), surfacePanels);
  ASSERT_EQ(centroids.size(), 3 * elevation.size());
  int upstream = 0;
  for (std::size_t p = 0; p < elevation.size(); ++p) {
    const double x = centroids[3 * p];
    const double y = centroids[3 * p + 1];
    if (x < 4.0 || x > 12.0 || std::abs(y) > 1.5) {
      continue;
    }
    ++upstream;
    const std::complex<double> expected = macCamyFuchs(k, radius, x, y);
    EXPECT_NEAR(elevation[p] / amplitude / std::abs(expected), 1.0, 0.02) << "x " << x << " y " << y;
    EXPECT_NEAR(std::remainder(phase[p] - std::arg(expected) * 180.0 / M_PI, 360.0), 0.0, 2.0)
        << "x " << x << " y " << y;
  }
  EXPECT_GE(upstream, 4);

  const std::string hull = readText(out / "hull_harmonic.vtp");
  const std::vector<double> hullCentroids = dataArray(hull, "panel_centroid_m");
  const std::vector<double> pressure = dataArray(hull, "pressure_amplitude_Pa");
  ASSERT_EQ(static_cast<long long>(pressure.size()), hullPanels);
  int side = 0;
  for (std::size_t p = 0; p < pressure.size(); ++p) {
    const double y = hullCentroids[3 * p + 1];
    const double z = hullCentroids[3 * p + 2];
    if (y < 0.45 || z > -1.0 || z < -2.7) {
      continue;
    }
    ++side;
    const double x = hullCentroids[3 * p];
    const double angle = std::atan2(y, x);
    const double expected =
        kRho * kGravity * amplitude * std::exp(k * z) *
        std::abs(macCamyFuchs(k, radius, radius * std::cos(angle), radius * std::sin(angle)));
    EXPECT_NEAR(pressure[p] / expected, 1.0, 0.03) << "z " << z;
  }
  EXPECT_GE(side, 2);

  for (const char* name :
       {"wave_elevation.png", "wave_amplitude.png", "hull_pressure_amplitude.png", "motions.png"}) {
    const auto size = helmwave::testing::pngSize(figures / name);
    EXPECT_GT(size.first, 100U) << name;
    EXPECT_GT(size.second, 100U) << name;
  }
}

// With less memory available than the run needs (the override HELMWAVE_AVAILABLE_MEMORY_BYTES), the run is
// refused before assembly, quickly, with one line naming the sizes and the flags that reduce them.
TEST(CliSeakeepingOutput, RunThatDoesNotFitTheMemoryIsRefusedAtOnce) {
  ::setenv("HELMWAVE_AVAILABLE_MEMORY_BYTES", "20000000", 1);
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = runCli(
      "seakeeping --hull cylinder:r=0.5,draft=3 --panels 300 --wave-length 10 --amplitude 0.05 --dofs none",
      true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const CliRun radiation = runCli("radiation --hull cylinder:r=0.5,draft=3 --panels 300 --omega 2.5", true);
  ::unsetenv("HELMWAVE_AVAILABLE_MEMORY_BYTES");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  for (const char* part : {"helmwave-cli: error: seakeeping: the run would need about", "are available",
                           "--fs-panels-per-wavelength", "--fs-domain", "--panels"}) {
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  }
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(radiation.exitCode, 1) << radiation.output;
  EXPECT_NE(radiation.output.find("--fs-panels-per-wavelength"), std::string::npos) << radiation.output;
}

// The estimate is printed on stderr before the work starts and given in --json; its memory is within a
// factor 1.5 of the measured peak resident size of the run (wait4 of the child). The estimate counts the
// process's resident size before assembly (about 90 MB of code and libraries, VTK and OSMesa included) and
// the matrices (about 100 MB here).
TEST(CliSeakeepingOutput, EstimatedMemoryIsWithinFactorOneAndAHalfOfThePeak) {
  const std::string arguments =
      "radiation --hull cylinder:r=0.5,draft=3 --panels 300 --dof heave --omega 2.5 --periods 5 "
      "--fs-panels-per-wavelength 20 --json";
  const auto output = helmwave::testing::scratchDirectoryFor("seakeeping_output") / "estimate.txt";
  int exitCode = -1;
  const double peak = runMeasuringPeak(arguments, output, exitCode);
  const std::string text = readText(output);
  ASSERT_EQ(exitCode, 0) << text;
  const std::size_t line = text.find("estimate: N = ");  // stderr, before the JSON of stdout
  const std::size_t object = text.find('{');
  ASSERT_NE(line, std::string::npos) << text;
  ASSERT_NE(object, std::string::npos) << text;
  EXPECT_LT(line, object);
  const auto json = nlohmann::json::parse(text.substr(object));
  ASSERT_TRUE(json.contains("estimated_seconds"));
  EXPECT_GT(json["estimated_seconds"].get<double>(), 0.0);
  const double estimate = json["estimated_memory_bytes"].get<double>();
  EXPECT_GT(estimate, 5e7);
  std::printf("peak %.1f MB, estimate %.1f MB\n", peak / 1e6, estimate / 1e6);
  EXPECT_LT(peak / estimate, 1.5) << "peak " << peak << " estimate " << estimate;
  EXPECT_GT(peak / estimate, 1.0 / 1.5) << "peak " << peak << " estimate " << estimate;
}

// A --figures directory that cannot be created fails in the first second, before any assembly, with one line
// naming it.
TEST(CliSeakeepingOutput, UnwritableFiguresDirectoryFailsBeforeTheRun) {
  const auto blocker = helmwave::testing::scratchDirectoryFor("seakeeping_output") / "a_file";
  std::ofstream(blocker) << "not a directory\n";
  const auto start = std::chrono::steady_clock::now();
  const CliRun r = runCli(
      "seakeeping --hull cylinder:r=0.5,draft=3 --panels 300 --wave-length 10 "
      "--amplitude 0.05 --figures " +
          (blocker / "figures").string(),
      true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("cannot create figure directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("estimate:"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 5.0);
}
