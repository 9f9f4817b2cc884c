// The readers of the inputs under random damage: a site file, an atlas export, a head history, a district,
// a survey and the scenes, each cut, spliced and bit-flipped thousands of times (mt19937_64,
// fixed seeds). Every damaged input must read or be refused with suffosion's own error, which names the
// place and the fix: no other exception, no crash (run under the sanitizers with SUFFOSION_SANITIZE=ON).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "hazard/assessment.hpp"
#include "hazard/atlas.hpp"
#include "hazard/district.hpp"
#include "hazard/site.hpp"
#include "solver/core/error.hpp"
#include "solver/scene/fluid_scene.hpp"
#include "solver/scene/sinkhole_scene.hpp"

using namespace suffosion;

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// One random damage: a byte changed, a byte removed, a stretch repeated, the text cut, a line swapped in
// from elsewhere in it, or one of the characters that break parsers put in.
std::string damaged(const std::string& text, std::mt19937_64& rng) {
  if (text.empty()) return text;
  std::string t = text;
  const auto at = [&](std::size_t n) { return std::size_t(rng() % std::max<std::size_t>(1, n)); };
  const char specials[] = {'\0', '"', '\'', '[', ']', '{', '}', '=', ',', '#', '\n', '.', '-', 'e', '\\', char(0xff)};
  switch (rng() % 6) {
    case 0: t[at(t.size())] = char(rng() & 0xff); break;
    case 1: t.erase(at(t.size()), 1); break;
    case 2: {
      const std::size_t from = at(t.size()), length = 1 + at(40);
      t.insert(at(t.size()), t.substr(from, length));
      break;
    }
    case 3: t.resize(at(t.size())); break;
    case 4: {
      const std::size_t a = t.rfind('\n', at(t.size())), b = t.find('\n', at(t.size()));
      if (a != std::string::npos && b != std::string::npos && b > a) t.insert(at(t.size()), t.substr(a, b - a));
      break;
    }
    default: t.insert(at(t.size()), 1, specials[at(sizeof specials)]); break;
  }
  return t;
}

// Reads `text` with `read` after `rounds` rounds of damage each time; counts what read and what was refused.
template <class Read>
void fuzz(const std::string& text, std::uint64_t seed, int cases, Read read) {
  std::mt19937_64 rng(seed);
  int accepted = 0, refused = 0;
  for (int k = 0; k < cases; ++k) {
    std::string t = text;
    for (int d = 0, n = 1 + int(rng() % 4); d < n; ++d) t = damaged(t, rng);
    try {
      read(t);
      ++accepted;
    } catch (const Error& e) {
      ++refused;
      if (e.where().empty() || e.fix().empty()) FAIL("an error without its place or fix: " << e.what() << "\ninput:\n" << t);
    } catch (const std::exception& e) {
      FAIL("not suffosion's error: " << e.what() << "\ninput:\n" << t);
    }
  }
  INFO(accepted << " read, " << refused << " refused");
  CHECK(refused > 0);  // the damage reached the checks
}

std::string scratch(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("suffosion_fuzz_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

const std::string src = SUFFOSION_SOURCE_DIR;

}  // namespace

TEST_CASE("Fuzzed site files are read or refused with a place and a fix", "[hazard][fuzz]") {
  const std::string site = file_text(src + "/data/sites/checy_2016.toml");
  fuzz(site, 1, 3000, [&](const std::string& t) { hazard::read_site(t, src + "/data/sites/fuzzed.toml"); });
}

TEST_CASE("Fuzzed atlas exports are read or refused with a place and a fix", "[hazard][fuzz]") {
  const std::string atlas = file_text(src + "/data/atlas/atlas_runs.csv");
  fuzz(atlas, 2, 400, [&](const std::string& t) { hazard::read_atlas(t, "fuzzed_atlas.csv"); });
}

TEST_CASE("Fuzzed head histories, districts and surveys are read or refused with a place and a fix", "[hazard][fuzz]") {
  const hazard::Site base = hazard::read_site_file(src + "/data/sites/checy_2016.toml");
  fuzz("# a flood\ntime_s,surface_head_m\n0,0\n86400,1.5\n172800,2.0\n259200,0\n", 3, 1500,
       [&](const std::string& t) { hazard::read_head_history(scratch("heads.csv", t)); });
  fuzz(file_text(src + "/data/sites/checy_streets.csv"), 4, 1500,
       [&](const std::string& t) { hazard::read_district(base, scratch("district.csv", t)); });
  fuzz(file_text(src + "/data/field/checy_2016.csv"), 5, 1500,
       [&](const std::string& t) { hazard::read_field_survey(scratch("survey.csv", t)); });
}

TEST_CASE("Fuzzed sinkhole and fluid scenes are read or refused with a place and a fix", "[scene][fuzz]") {
  fuzz(file_text(src + "/data/scenes/paper_dropout.toml"), 6, 2000,
       [&](const std::string& t) { scene::read_sinkhole_scene(t, "fuzzed.toml"); });
  fuzz(file_text(src + "/data/scenes/demo_fluid.toml"), 7, 2000,
       [&](const std::string& t) { scene::read_fluid_scene(t, "fuzzed.toml"); });
}
