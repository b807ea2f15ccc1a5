// The source of the precompiled-header libraries of the fuzz build (fuzz_pch.hpp).
