// The folders and programs of this build that the tests use: the shipped resources and the target
// images rendered at build time (app/build_folders.hpp), the source folder, the program under
// test, the stand-in devices of the hardware tests and the folder for the window tests'
// screenshots. The paths live in generated sources (build_paths.cpp from build_paths.cpp.in,
// app/build_folders.cpp), not in this header or in -D definitions: every translation unit holding
// this checkout's absolute paths would miss the ccache entries of another clone.
#pragma once

#include "app/build_folders.hpp"

namespace handover::testing {

const char* buildSourceDir() noexcept;           // <source>
const char* buildStudioBinary() noexcept;        // <build>/app/handover-studio
const char* buildUiArtifactsDir() noexcept;      // <build>/tests/ui/artifacts
const char* buildWsgPeerBinary() noexcept;       // <build>/tests/hardware/wsg-peer
const char* buildSunTouchPeerBinary() noexcept;  // <build>/tests/hardware/suntouch-peer
const char* buildWorldPeerBinary() noexcept;     // <build>/tests/hardware/world-peer

}  // namespace handover::testing

#define HANDOVER_RESOURCE_DIR (::handover::app::buildResourceDir())
#define HANDOVER_TARGET_DIR (::handover::app::buildTargetDir())
#define HANDOVER_SOURCE_DIR (::handover::testing::buildSourceDir())
#define HANDOVER_STUDIO_BINARY (::handover::testing::buildStudioBinary())
#define HANDOVER_UI_ARTIFACTS (::handover::testing::buildUiArtifactsDir())
