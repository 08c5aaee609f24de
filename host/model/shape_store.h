#pragma once
// Loaded shape models for the life of the process, keyed by file and units: the plain-data
// models (DynamicsModel, EngineSettings, AnalysisModel) hold raw pointers into them, and every
// factory call for the same campaign shares one copy.
#include <memory>
#include <string>

#include "host/model/shape_mesh.h"
#include "host/model/shape_reader.h"

namespace eglider {

// Reads, validates and precomputes the shape once; InputError on a bad file.
std::shared_ptr<const PolyhedronData> load_polyhedron(const std::string& path, ShapeUnits units);

}  // namespace eglider
