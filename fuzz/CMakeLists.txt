# libFuzzer targets, one per reader of outside input (LGT_FUZZ=ON, clang only; see
# scripts/fuzz.sh). Each links the library that holds its reader, built like the rest of
# this tree with ASan + UBSan and libFuzzer's coverage (-fsanitize=fuzzer-no-link).
function(lgt_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(lgt_fuzzers fuzz_${name})
endfunction()

add_custom_target(lgt_fuzzers)
lgt_fuzzer(net_xml lgt::maps)
lgt_fuzzer(av2_json lgt::maps)
lgt_fuzzer(sumocfg lgt::sim)
lgt_fuzzer(manifest lgt::scenarios)
lgt_fuzzer(events lgt::scenarios)
lgt_fuzzer(score_csv lgt::sim)
lgt_fuzzer(shard lgt::predictor)
# The checkpoint reader is LibTorch's side (liblgt_torch.so, loaded by torch_backend()).
lgt_fuzzer(checkpoint lgt::torch lgt::predictor)
