// A corpus of hostile inputs, run as a user would: every case must exit with its code and one
// line naming what was wrong, leave no file and no temporary behind, and leave the inputs
// byte for byte as they were. The cases are the kinds that crashed, hung, overwrote an input or
// were accepted before: devices read forever, outputs that are inputs, nan and inf where a
// finite number is meant, a quote left open, masses whose sum overflows, keys and arrays nested
// deep enough to overflow the parser's stack, a disk that fills while a file is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "support/run_shellfrag.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

namespace fs = std::filesystem;

std::string source(const std::string& relative) { return std::string(SHELLFRAG_SOURCE_DIR) + "/" + relative; }

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A key of 40001 dotted parts (200 KB): toml++ recursed once per part and overflowed the stack.
std::string deep_key() {
  std::string key = "a";
  for (int k = 0; k < 40000; ++k) key += ".a";
  return key;
}

// A PNG of the given header (IHDR) and a token of image data: a decoder believes its size.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    // The CRC is not checked before the size is read; zeros do.
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + std::string(4, '\0');
  };
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 0, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", std::string("x\x9c\x03\x00", 4)) +
         chunk("IEND", "");
}

// Every file and folder of the folder, with the size and a hash of each file's bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_directory()) {
      files[fs::relative(entry.path(), dir).string()] = "folder";  // an empty output folder counts
      continue;
    }
    if (!entry.is_regular_file()) continue;
    const std::string bytes = testing::read_file(entry.path());
    files[fs::relative(entry.path(), dir).string()] =
        std::to_string(bytes.size()) + " bytes, hash " + std::to_string(std::hash<std::string>{}(bytes));
  }
  return files;
}

// What differs between two snapshots, by name.
std::string differences(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, what] : a) {
    const auto it = b.find(name);
    if (it == b.end())
      out += " removed " + name + ";";
    else if (it->second != what)
      out += " changed " + name + ";";
  }
  for (const auto& [name, what] : b) {
    if (!a.contains(name)) out += " new " + name + ";";
  }
  return out;
}

// The inputs every case may use, in one folder (the cases run inside it).
class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(source("data/scans/egg-1.png"), dir_ / "img.png");
    fs::copy_file(source("data/scenes/impact-small.toml"), dir_ / "s.toml");
    write(dir_ / "m.txt", "1\n2\n3\n4\n5\n");
    write(dir_ / "scan.toml", "# scan settings: all defaults\n");
    write(dir_ / "q.csv", "mass,label\n3,\"a\n4,b\n");
    write(dir_ / "big.txt", "1e308\n1.5e308\n1.7e308\n1.6e308\n");
    write(dir_ / "deep-key.toml", deep_key() + " = 1\n");
    write(dir_ / "deep-table.toml", "[" + deep_key() + "]\nx = 1\n");
    write(dir_ / "deep-array.toml", "x = " + std::string(50000, '[') + std::string(50000, ']') + "\n");
    write(dir_ / "huge.png", png_claiming(100000, 100000));  // past the decoders' 2^30 pixels
    write(dir_ / "bomb.png", png_claiming(30000, 30000));    // 0.9 Gpx in 57 bytes
    write(dir_ / "empty.txt", "");
    write(dir_ / "dup-col.csv", "mass,mass\n1,2\n3,4\n");
    write(dir_ / "ragged.csv", "name,mass\na,5,9\nb,6\n");  // an unquoted comma shifts row 1
    fs::copy_file(source("tests/data/hostile/global-heap-loop.h5"), dir_ / "heap.h5");
    fs::copy_file(source("tests/data/hostile/vlen-index-crash.h5"), dir_ / "crash.h5");
    fs::create_directories(dir_ / "folder");
    fs::create_directories(dir_ / "folder.xdmf");
    // A small run file for render-scan.
    const Result r = shellfrag("simulate " + q(dir_ / "s.toml") + " -o " + q(dir_ / "r.h5") +
                               " --set mesh.nodes=150 --set time.max_time=0.003 --set load.energy=2000");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    before_ = snapshot(dir_.path());
  }

  // Runs `shellfrag ARGS` in the folder (optionally under a shell prefix such as a file-size
  // limit) and checks the exit code, the one-line message and that nothing changed.
  void expect_refused(const std::string& args, int code, const std::string& message, const std::string& prefix = "") {
    SCOPED_TRACE(args);
    const fs::path base = dir_.path().parent_path() / dir_.path().filename();  // beside the folder, not in it
    const fs::path err = base.string() + ".stderr", script = base.string() + ".sh";
    write(script, "cd " + q(dir_.path()) + "\n" + prefix + "'" + std::string(SHELLFRAG_EXE) + "' " + args +
                      " >/dev/null 2>" + q(err) + "\n");
    const int status = std::system(("bash " + q(script)).c_str());
    const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const std::string text = testing::read_file(err);
    fs::remove(err);
    fs::remove(script);
    EXPECT_EQ(exit_code, code) << text;
    EXPECT_TRUE(contains(text, message)) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    const std::string changed = differences(before_, snapshot(dir_.path()));
    EXPECT_TRUE(changed.empty()) << "files:" << changed;
  }

  TempDir dir_;
  std::map<std::string, std::string> before_;
};

TEST_F(HostileInput, DevicesAndFoldersAreRefusedNotReadForever) {
  expect_refused("info /dev/zero", 1, "/dev/zero: not a regular file (a character device)");
  expect_refused("fit /dev/zero", 1, "/dev/zero: not a regular file");
  expect_refused("convert /dev/zero -o z.txt", 1, "/dev/zero: not a regular file");
  expect_refused("fit /dev/null", 1, "/dev/null: not a regular file");
  expect_refused("info folder", 1, "folder: not a regular file (a directory)");
  expect_refused("simulate folder -o x.h5", 1, "folder: not a regular file (a directory)");
}

TEST_F(HostileInput, AnOutputThatIsAnInputOrAnotherOutputIsRefusedBeforeAnythingRuns) {
  expect_refused("scan img.png -o same.h5 --csv same.h5", 2, "--csv same.h5: is also the output of -o");
  expect_refused("scan img.png -o exp.h5 --csv img.png", 2, "--csv img.png: is the input img.png");
  expect_refused("scan img.png -o exp.h5 --csv folder/../img.png", 2, "is the input img.png");
  expect_refused("scan img.png --config scan.toml -o e.h5 --csv scan.toml", 2, "is the input scan.toml");
  expect_refused("convert m.txt -o m.txt", 2, "-o m.txt: is the input m.txt");
  expect_refused("convert m.txt -o ./m.txt", 2, "is the input m.txt");
  expect_refused("render-scan r.h5 -o egg.png --truth r.h5", 2, "--truth r.h5: is the input r.h5");
  expect_refused("simulate s.toml -o s.toml", 2, "use the extension .h5 or .hdf5");
  expect_refused("simulate s.toml -o run.txt", 2, "-o run.txt: a run file is HDF5");
  // The second of two outputs cannot be written: found before the first is (no run.h5 left).
  expect_refused("simulate s.toml -o folder.h5", 1, "folder.xdmf: is a folder");
}

TEST_F(HostileInput, NanAndInfinityAreNotNumbersInRange) {
  expect_refused("fit m.txt --xmin nan", 2, "--xmin: must be a finite number > 0, got nan");
  expect_refused("fit m.txt --xmin inf", 2, "--xmin: must be a finite number > 0, got inf");
  expect_refused("fit m.txt --xmax -1", 2, "--xmax: must be a finite number > 0, got -1");
  expect_refused("fit m.txt --significance nan", 2, "--significance: must be a finite number in [0, 1]");
  expect_refused("simulate s.toml -o x.h5 --set load.energy=inf", 1, "'load.energy' = inf is out of range");
  expect_refused("simulate s.toml -o x.h5 --set time.max_time=nan", 1, "time.max_time");
}

// An error echoes what was wrong, not 5000 characters of it.
TEST_F(HostileInput, AHugeValueIsEchoedShort) {
  const std::string number(5000, '1'), word(5000, 'x');
  expect_refused("simulate s.toml -o x.h5 --set mesh.nodes=" + number, 1, "...(5012 characters)");
  expect_refused("simulate s.toml -o x.h5 --set load.kind=" + word, 1, "...(");
  expect_refused("fit m.txt --xmin " + number, 2, "...(5000 characters)");
  expect_refused(word, 2, "unknown subcommand");
}

TEST_F(HostileInput, BrokenTextSamplesAreErrorsNotOtherMasses) {
  expect_refused("fit q.csv", 1, "q.csv:2: a double quote is not closed on this line");
  expect_refused("info big.txt", 1, "big.txt: the masses sum beyond the largest double");
  expect_refused("convert big.txt -o b.h5", 1, "the masses sum beyond the largest double");
}

// A sweep index of another layout names the file, not just "JSON: no key".
TEST_F(HostileInput, AMalformedSweepIndexIsNamed) {
  fs::create_directories(dir_ / "sweep-a");
  fs::create_directories(dir_ / "sweep-b");
  write(dir_ / "sweep-a" / "sweep.json", "{}\n");
  write(dir_ / "sweep-b" / "sweep.json", "{\"tasks\": [{\"name\": 3}]}\n");
  before_ = snapshot(dir_.path());
  expect_refused("criticality sweep-a --no-plots", 1, "sweep-a/sweep.json: not a sweep index (JSON: no key \"tasks\")");
  expect_refused("criticality sweep-b --no-plots", 1, "sweep-b/sweep.json: not a sweep index");
}

TEST_F(HostileInput, DeepKeysAndArraysAreErrorsNotStackOverflows) {
  expect_refused("simulate deep-key.toml -o x.h5", 1, "deep-key.toml:1: a key of more than 64 dotted parts");
  expect_refused("simulate deep-table.toml -o x.h5", 1, "deep-table.toml:1: a key of more than 64 dotted parts");
  expect_refused("simulate deep-array.toml -o x.h5", 1, "arrays or tables nested more than 64 deep");
  expect_refused("sweep deep-key.toml -o out", 1, "a key of more than 64 dotted parts");
  expect_refused("scan img.png --config deep-key.toml -o e.h5", 1, "a key of more than 64 dotted parts");
  expect_refused("simulate s.toml -o x.h5 --set " + deep_key() + "=1", 1, "a key of more than 64 dotted parts");
  expect_refused("simulate s.toml -o x.h5 --set 'mesh.nodes=" + std::string(100, '[') + std::string(100, ']') + "'", 1,
                 "nested more than 64 deep");
}

// A full disk (here a file-size limit: writes past it fail with EFBIG, the signal ignored):
// the error, exit 1, no temporary left, and no crash at exit (HDF5's exit clean-up used to
// close the file it could not close again, and segfaulted).
TEST_F(HostileInput, AFullDiskIsAnErrorNotACrash) {
  const std::string limit = "trap '' XFSZ\nulimit -f 40\n";
  expect_refused("simulate s.toml -o run.h5", 1, "run.h5", limit);
  expect_refused("scan img.png -o e.h5", 1, "e.h5: writing the HDF5 file failed", limit);
  expect_refused("convert m.txt -o c.h5", 1, "c.h5", "trap '' XFSZ\nulimit -f 1\n");
  // criticality's outputs are renamed together: a full disk left an empty folder, or the JSON
  // without its tables.
  write(dir_ / "sw.toml",
        "[scene]\nfile = 's.toml'\nset = 'mesh.nodes=150; time.max_time=0.003'\n"
        "[control]\nparameter = 'energy'\nmin = 200.0\nmax = 2000.0\npoints = 4\n[seeds]\ncount = 1\n");
  ASSERT_EQ(shellfrag("sweep " + q(dir_ / "sw.toml") + " -o " + q(dir_ / "sweep")).exit_code, 0);
  before_ = snapshot(dir_.path());
  expect_refused("criticality sweep -o crit --no-plots", 1, "crit/criticality", "trap '' XFSZ\nulimit -f 1\n");
}

// A file that claims far more pixels or values than memory holds is refused with its numbers
// before anything is allocated (a 57-byte PNG claimed 0.9 Gpx; a decoder bomb ended in
// std::bad_alloc or OpenCV's raw assertion text).
TEST_F(HostileInput, HugeClaimsAreRefusedWithTheirNumbers) {
  expect_refused("info huge.png", 1, "huge.png: 100000 x 100000 px is larger than the decoder reads");
  expect_refused("scan huge.png -o e.h5", 1, "huge.png: 100000 x 100000 px is larger than the decoder reads");
  expect_refused("scan bomb.png -o e.h5", 1, "bomb.png: 30000 x 30000 px needs about 2.7 GB of memory; ",
                 "export SHELLFRAG_MEMORY_LIMIT=2G\n");
  expect_refused("info r.h5", 1, "/fragments/mass: a dataset of", "export SHELLFRAG_MEMORY_LIMIT=100\n");
  expect_refused("scan img.png -o e.h5", 1, "SHELLFRAG_MEMORY_LIMIT = 'lots': expected a positive number of bytes",
                 "export SHELLFRAG_MEMORY_LIMIT=lots\n");
}

// Found by fuzzing: libhdf5 1.10 loops forever on a global heap object of size 0 while it reads
// a variable-length string (h5py's default); the file is the fuzzer's own input.
TEST_F(HostileInput, AHeapThatWouldHangLibhdf5IsACorruptFile) {
  const std::string message = "heap.h5:/fragments@unit: corrupt file: the global heap collection at byte 6200";
  expect_refused("info heap.h5", 1, message, "timeout 60 ");
  expect_refused("fit heap.h5", 1, message, "timeout 60 ");
  expect_refused("report --experiment heap.h5 -o rep", 1, message, "timeout 60 ");
  // A corrupt heap index crashed libhdf5 (SIGSEGV); the read now runs in a child process.
  expect_refused("info crash.h5", 1, "crash.h5:/fragments@unit: cannot read attribute", "timeout 60 ");
}

// A value that the user typed as an option is named as typed; values whose products overflow, or
// step counts no machine finishes, are refused for what they are, not as an instability.
TEST_F(HostileInput, ValuesAreNamedAsTypedAndRefusedForTheirRealCause) {
  expect_refused("simulate s.toml -o x.h5 --seed -1", 1, "--seed -1: key 'seed' = -1 is out of range");
  expect_refused("scan img.png -o e.h5 --threshold 99999", 1, "--threshold 99999: key 'threshold.value'");
  expect_refused("report --experiment m.txt -o rep --seed -3", 2, "--seed: must be a whole number in [0, 2^53]");
  expect_refused("render-scan r.h5 -o e.png --seed 1e3", 2, "--seed: must be a whole number in [0, 2^53], got 1e3");
  expect_refused("criticality folder --seed 99999999999999999999", 2, "--seed: must be a whole number");
  expect_refused("fit m.txt --xmin 2 --xmax 1.5", 2, "--xmax 1.5: must be above --xmin 2");
  expect_refused("simulate s.toml -o x.h5 --set time.dt=1e-300", 1, "is more than 1e10 steps; raise time.dt");
  expect_refused("simulate s.toml -o x.h5 --set mesh.radius=1e300", 1, "'mesh.radius' = 1e+300 is out of range");
  expect_refused("simulate s.toml -o x.h5 --set 'name=\"q\"\xA8\xA8'", 2, "--set name: not valid UTF-8 text");
  expect_refused("simulate s.toml -o x.h5 --set mesh.nodes=3", 1, "'mesh.nodes' = 3 is out of range, allowed [8,");
}

// Every subcommand, given what it cannot use: one line, nothing written (not even a folder).
TEST_F(HostileInput, EverySubcommandRefusesWhatItCannotUseAndWritesNothing) {
  expect_refused("report -o rep", 2,
                 "give at least one --experiment, --model, --numerics, --criticality or --match file");
  expect_refused("report --model m.txt -o rep", 1, "m.txt: not an HDF5 run file");
  expect_refused("criticality folder", 1, "folder: no run files");
  expect_refused("numerics s.toml -o num --set time.dt=-1", 1, "'time.dt' = -1 is out of range, allowed (0, inf)");
  expect_refused("sweep s.toml -o sw", 1, "s.toml: key 'scene.file' is required");
  expect_refused("render-scan m.txt -o e.png", 1, "m.txt: not an HDF5 file");
  expect_refused("render-scan r.h5 -o e.jpg", 2, "render-scan writes PNG");
  expect_refused("scan folder -o e.h5", 1, "folder: folder holds no image");
  expect_refused("convert m.txt -o m.xyz", 2, "cannot tell the output format from the extension '.xyz'");
  expect_refused("fit empty.txt", 1, "empty.txt: empty sample (no masses to fit)");
  expect_refused("fit img.png", 1, "img.png: binary data, not a text or CSV mass list");
  // An output folder that is a file is found before minutes of work, not after.
  expect_refused("numerics s.toml -o m.txt", 1, "m.txt: exists and is not a folder");
  expect_refused("criticality folder -o m.txt/sub", 1, "m.txt: exists and is not a folder (above m.txt/sub)");
  expect_refused("report --model r.h5 -o s.toml", 1, "s.toml: exists and is not a folder");
}

// The second corpus (a fresh hostile try after the first was fixed): each of these was accepted
// with exit 0 or named the wrong cause.
TEST_F(HostileInput, AmbiguousTablesConflictingSweepsAndMisleadingAdviceAreRefused) {
  expect_refused("convert dup-col.csv -o x.h5", 1, "dup-col.csv:1: the header row names the 'mass' column twice");
  expect_refused("convert ragged.csv -o x.h5", 1, "ragged.csv:2: row has 3 fields, the header row 2");
  expect_refused("fit m.txt --ls-range 5:1", 2, "--ls-range '5:1': LO must be below HI");
  write(dir_ / "sw-energy.toml",
        "[scene]\nfile = \"s.toml\"\nset = \"mesh.nodes=150; load.energy=5\"\n"
        "[control]\nparameter = \"energy\"\nmin = 100\nmax = 200\npoints = 2\n");
  write(dir_ / "sw-seed.toml",
        "[scene]\nfile = \"s.toml\"\nset = \"seed=7\"\n"
        "[control]\nparameter = \"energy\"\nmin = 100\nmax = 200\npoints = 2\n");
  before_ = snapshot(dir_.path());
  expect_refused("sweep sw-energy.toml -o sw", 1, "scene.set: 'load.energy=5' sets what the sweep sets for every task");
  expect_refused("sweep sw-seed.toml -o sw", 1, "(use seeds.first and seeds.count)");
  // An automatic step is within its limit: an overflow comes from the scene's values.
  expect_refused("simulate s.toml -o x.h5 --set mesh.nodes=150 --set material.youngs_modulus=1e300", 1,
                 "time.dt was automatic, within the stability limit: check the scene's material and load values");
}

}  // namespace
}  // namespace shellfrag
