// The folders of this build that the tests read: the shipped resources and the target images
// rendered at build time. The paths live in one generated file (build_paths.cpp, from
// build_paths.cpp.in) compiled into handover_build_paths, not in this header or in -D
// definitions: every translation unit holding this checkout's absolute paths would miss the
// ccache entries of another clone.
#pragma once

namespace handover::testing {

const char* buildResourceDir() noexcept;  // <source>/resources
const char* buildTargetDir() noexcept;    // <build>/resources/targets

}  // namespace handover::testing

#define HANDOVER_RESOURCE_DIR (::handover::testing::buildResourceDir())
#define HANDOVER_TARGET_DIR (::handover::testing::buildTargetDir())
