// The translation unit that builds the tests' precompiled header (tests/CMakeLists.txt): gtest,
// nlohmann::json, Eigen and the mechanism reader, parsed once instead of in every test file.
