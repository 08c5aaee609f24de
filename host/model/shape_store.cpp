#include "host/model/shape_store.h"

#include <map>
#include <mutex>
#include <utility>

namespace eglider {

std::shared_ptr<const PolyhedronData> load_polyhedron(const std::string& path, ShapeUnits units) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, ShapeUnits>, std::shared_ptr<const PolyhedronData>> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = loaded[{path, units}];
  if (!slot)
    slot = std::make_shared<const PolyhedronData>(build_polyhedron(read_shape_file(path, units)));
  return slot;
}

}  // namespace eglider
