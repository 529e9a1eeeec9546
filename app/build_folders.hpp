// The folders of this build that the program falls back on when it is not installed: the shipped
// resources (<source>/resources) and the target images rendered at build time
// (<build>/resources/targets). They live in one generated source (build_folders.cpp, from
// build_folders.cpp.in), not in -D definitions: a translation unit holding this checkout's
// absolute paths misses the ccache entries of every other clone.
#pragma once

namespace handover::app {

const char* buildResourceDir() noexcept;
const char* buildTargetDir() noexcept;

}  // namespace handover::app
