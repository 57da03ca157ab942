// Suite manifests (lgt suite, lgt collect --manifest): JSON with line-accurate checks.
#include "fuzz_common.h"
#include "lgt/scenarios/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lgt::scenarios::ManifestOptions options;
  options.check_files = false;  // no scenario files behind fuzzed names
  options.known_predictors = {"cv", "lane", "lgt"};
  lgt::fuzz::expect_clean([&] {
    lgt::scenarios::SuiteManifest partial;
    for (const auto& p : lgt::scenarios::check_manifest(text, "fuzz.json", options, &partial)) {
      lgt::scenarios::format_problem("fuzz.json", p);
    }
    lgt::scenarios::parse_manifest(text, "fuzz.json", options);
  });
  return 0;
}
