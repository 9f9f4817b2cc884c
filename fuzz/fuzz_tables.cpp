// libFuzzer target: the CSV readers (fast-cpp-csv-parser) of an atlas export, a lab file, a head history,
// a district and a field survey, and an export imported into a store (in memory); the input's first byte
// chooses the reader, the rest is the file.
#include <string>

#include "data/lab/lab_results.hpp"
#include "data/store/results_store.hpp"
#include "fuzz/fuzz_support.hpp"
#include "hazard/atlas.hpp"
#include "hazard/assessment.hpp"
#include "hazard/district.hpp"
#include "hazard/site.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, unsigned long size) {
  using namespace suffosion;
  if (size == 0) return 0;
  const char* body = reinterpret_cast<const char*>(data) + 1;
  const std::size_t length = size - 1;
  switch (data[0] % 6) {
    case 0: return fuzzing::read_or_refuse([&] { hazard::read_atlas(std::string(body, length), "fuzzed_atlas.csv"); });
    case 1: return fuzzing::read_or_refuse([&] { data::read_lab_results(fuzzing::as_file("lab.csv", body, length)); });
    case 2: return fuzzing::read_or_refuse([&] { hazard::read_head_history(fuzzing::as_file("heads.csv", body, length)); });
    case 3:
      return fuzzing::read_or_refuse([&] {
        static const hazard::Site base = hazard::read_site_file(SUFFOSION_SOURCE_DIR "/data/sites/checy_2016.toml");
        hazard::read_district(base, fuzzing::as_file("district.csv", body, length));
      });
    case 4: return fuzzing::read_or_refuse([&] { hazard::read_field_survey(fuzzing::as_file("survey.csv", body, length)); });
    default:
      return fuzzing::read_or_refuse([&] {
        static data::ResultsStore store(":memory:");
        data::import_export_csv(store, std::string(body, length), "fuzzed_export.csv");
      });
  }
}
