#pragma once
// Umbrella header of the orbgpu public API.
#include "orbgpu/dump.hpp"
#include "orbgpu/extraction_times.hpp"
#include "orbgpu/extractor.hpp"
#include "orbgpu/extractor_config.hpp"
#include "orbgpu/features.hpp"
#include "orbgpu/scale_tables.hpp"
#include "orbgpu/stereo.hpp"
