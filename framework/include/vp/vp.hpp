#pragma once
// Everything a plugin author needs: the plugin entry point, stages, contracts and the SDK's payload types.
#include <vp/files.hpp>
#include <vp/image_files.hpp>
#include <vp/plugin.hpp>
#include <vp/recycling_pool.hpp>
#include <vp/run_record.hpp>
#include <vp/types/image.hpp>
#include <vp/types/measurements.hpp>
