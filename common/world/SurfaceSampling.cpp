#include "world/SurfaceSampling.hpp"

#include <cmath>
#include <random>

#include "world/CollisionChecker.hpp"

namespace ariadne::world {
namespace {

// How far in front of a sample the hidden test looks, m: small enough that a joint face between
// two pieces is hidden up to 1 um from the corner where it reaches the outside.
constexpr double kProbe = 1e-6;

class HiddenTest {
  public:
    explicit HiddenTest(const World& world) : world_(world), checker_(world) {}
    // True when the point just in front of p (along n) is not free space.
    bool Covered(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
        const Eigen::Vector3d q = p + kProbe * n;
        if (world_.has_floor && q.z() < 0.0) return true;
        if (world_.ceiling_m && q.z() > *world_.ceiling_m) return true;
        return checker_.SolidAt(q) >= 0;
    }

  private:
    const World& world_;
    CollisionChecker checker_;
};

struct Sampler {
    const World& world;
    const SurfaceSamplingConfig& config;
    const HiddenTest& hidden;
    std::mt19937_64 rng;
    SurfaceSamples out;

    double Uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
    std::size_t Count(double area) {
        return static_cast<std::size_t>(
            std::floor(area / (config.spacing_m * config.spacing_m) + Uniform()));
    }
    void Keep(const Eigen::Vector3d& p, const Eigen::Vector3d& n, std::int32_t object,
              bool two_sided) {
        if (config.drop_hidden && hidden.Covered(p, n) && (!two_sided || hidden.Covered(p, -n)))
            return;
        out.points.push_back(p);
        out.normals.push_back(n);
        out.object_index.push_back(object);
    }
    void Triangle(std::size_t t) {
        const auto& m = world.mesh;
        const auto& tri = m.triangles[t];
        const Eigen::Vector3d n = m.Normal(t);
        if (n.isZero()) return;
        const std::int32_t object = m.triangle_object[t];
        const bool two_sided = world.objects[static_cast<std::size_t>(object)].surface_only;
        const std::size_t count = Count(m.Area(t));
        for (std::size_t k = 0; k < count; ++k) {
            const double s = std::sqrt(Uniform());
            const double u = Uniform();
            const Eigen::Vector3d p = (1.0 - s) * m.vertices[tri[0]] +
                                      s * (1.0 - u) * m.vertices[tri[1]] +
                                      s * u * m.vertices[tri[2]];
            Keep(p, n, object, two_sided);
        }
    }
    void Plane(double z, const Eigen::Vector3d& n, int object, const Eigen::Vector2d& lo,
               const Eigen::Vector2d& hi) {
        const Eigen::Vector2d size = hi - lo;
        const std::size_t count = Count(size.x() * size.y());
        for (std::size_t k = 0; k < count; ++k) {
            const Eigen::Vector3d p(lo.x() + Uniform() * size.x(), lo.y() + Uniform() * size.y(),
                                    z);
            Keep(p, n, object, false);
        }
    }
};

}  // namespace

std::vector<std::string> Validate(const SurfaceSamplingConfig& c) {
    std::vector<std::string> errors;
    if (!(c.spacing_m > 0.0)) errors.push_back("spacing_m must be positive");
    if (!(c.floor_margin_m >= 0.0)) errors.push_back("floor_margin_m must be >= 0");
    return errors;
}

SurfaceSamples SampleSurfaces(const World& world, const SurfaceSamplingConfig& config) {
    const HiddenTest hidden(world);
    Sampler sampler{world, config, hidden, std::mt19937_64(config.seed), {}};
    const double per_m2 = 1.0 / (config.spacing_m * config.spacing_m);
    double area = 0.0;
    for (std::size_t t = 0; t < world.mesh.TriangleCount(); ++t) area += world.mesh.Area(t);
    auto [lo, hi] = PlanarExtent(world);
    lo -= Eigen::Vector2d::Constant(config.floor_margin_m);
    hi += Eigen::Vector2d::Constant(config.floor_margin_m);
    const double plane_area =
        (hi - lo).prod() * ((world.floor_index >= 0) + (world.ceiling_index >= 0));
    if ((area + plane_area) * per_m2 > static_cast<double>(config.max_samples)) {
        SurfaceSamples out;
        out.error = "about " +
                    std::to_string(static_cast<long long>((area + plane_area) * per_m2)) +
                    " samples exceed max_samples; use a larger spacing";
        return out;
    }
    for (std::size_t t = 0; t < world.mesh.TriangleCount(); ++t) sampler.Triangle(t);
    if (world.floor_index >= 0)
        sampler.Plane(0.0, Eigen::Vector3d::UnitZ(), world.floor_index, lo, hi);
    if (world.ceiling_index >= 0) {
        sampler.Plane(*world.ceiling_m, -Eigen::Vector3d::UnitZ(), world.ceiling_index, lo, hi);
    }
    return std::move(sampler.out);
}

}  // namespace ariadne::world
