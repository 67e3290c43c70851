// sinew.Model: an OpenSim model read once (the constant description) plus a pool
// of engine workspaces (Simbody state, NGV warm starts, buffers), one per
// concurrent call. A call takes a workspace from the pool (or builds one),
// resets it to the state a fresh Engine has (warm starts from the default
// pose), runs its frames with the GIL released and gives it back. So one Model
// may be used from several Python threads at once, and the result of a call
// depends only on its arguments — the same numbers as `sinew id` gives for the
// same q, to the bit (tests/python/test_model.py).
#pragma once

#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>

#include <Eigen/Core>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace sinew::python {

class EnginePool {
 public:
  EnginePool(const models::Model& model, engine::EngineOptions options) : model_(model), options_(options) {}

  /// A workspace for one call; returned to the pool when the lease ends.
  class Lease {
   public:
    Lease(EnginePool& pool, std::unique_ptr<engine::Engine> e) : pool_(&pool), e_(std::move(e)) {}
    Lease(Lease&&) = default;
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    engine::Engine& operator*() { return *e_; }
    engine::Engine* operator->() { return e_.get(); }

   private:
    EnginePool* pool_;
    std::unique_ptr<engine::Engine> e_;
  };

  /// A workspace reset to a fresh Engine's state (call without the GIL: may build one).
  Lease acquire();
  /// Workspaces built so far (for tests of the thread-safety rule).
  int built() const;

 private:
  const models::Model& model_;
  engine::EngineOptions options_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<engine::Engine>> free_;
  int built_ = 0;
};

class PyModel {
 public:
  PyModel(std::string path, bool opensim_cylinders);
  PyModel(const PyModel&) = delete;
  PyModel& operator=(const PyModel&) = delete;

  const std::string& path() const { return path_; }
  const models::Model& model() const { return model_; }
  bool opensimCylinders() const { return opensim_cylinders_; }
  const std::vector<std::string>& coordinates() const { return coordinates_; }
  const std::vector<std::string>& muscles() const { return muscles_; }
  const std::vector<std::string>& bodies() const { return bodies_; }
  const std::vector<bool>& rotational() const { return rotational_; }
  const std::vector<double>& defaultQ() const { return default_q_; }
  const std::vector<double>& rangeMin() const { return range_min_; }
  const std::vector<double>& rangeMax() const { return range_max_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  EnginePool& pool() { return *pool_; }

 private:
  std::string path_;
  bool opensim_cylinders_ = false;
  models::Model model_;
  std::vector<std::string> coordinates_, muscles_, bodies_, warnings_;
  std::vector<bool> rotational_;
  std::vector<double> default_q_, range_min_, range_max_;
  std::unique_ptr<EnginePool> pool_;
};

/// The engine options `sinew id` uses (PipelineOptions::opensim_cylinders).
engine::EngineOptions engineOptionsFor(bool opensim_cylinders);

}  // namespace sinew::python
