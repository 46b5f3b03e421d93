#include "scan_processing/ExportImage.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

namespace ariadne::scan_processing {
namespace {

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kFloor(170, 170, 170);
const cv::Scalar kCeiling(120, 190, 215);
const cv::Scalar kWall(180, 110, 30);
const cv::Scalar kUnassigned(70, 70, 70);
const cv::Scalar kBox(20, 20, 230);

cv::Scalar OtherColour(int surface) {
    static const std::array<cv::Scalar, 8> palette = {
        cv::Scalar(40, 160, 40),  cv::Scalar(200, 60, 160), cv::Scalar(30, 140, 230),
        cv::Scalar(160, 160, 20), cv::Scalar(90, 60, 200),  cv::Scalar(20, 200, 200),
        cv::Scalar(140, 80, 40),  cv::Scalar(60, 200, 120)};
    return palette[static_cast<std::size_t>(surface) % palette.size()];
}

cv::Scalar LineColour(const ScanProcessingResult& r, const SliceLine& line) {
    if (line.surface < 0) return kUnassigned;
    switch (r.surfaces[static_cast<std::size_t>(line.surface)].surface_class) {
        case SurfaceClass::kFloor:
            return kFloor;
        case SurfaceClass::kCeiling:
            return kCeiling;
        case SurfaceClass::kWall:
            return kWall;
        case SurfaceClass::kOther:
            return OtherColour(line.surface);
    }
    return kUnassigned;
}

// The eight corners of a box, bottom face first (counter-clockwise), then the top face.
std::array<Eigen::Vector3d, 8> BoxCorners(const geometry::OrientedBox& box) {
    std::array<Eigen::Vector3d, 8> c;
    const auto foot = geometry::FootprintCorners(box);
    for (std::size_t i = 0; i < 4; ++i) {
        c[i] = Eigen::Vector3d(foot[i].x(), foot[i].y(), box.z_min_m);
        c[i + 4] = Eigen::Vector3d(foot[i].x(), foot[i].y(), box.z_max_m);
    }
    return c;
}

/// A projection of the level frame into one panel of the figure.
class View {
  public:
    virtual ~View() = default;
    virtual std::optional<cv::Point> Project(const Eigen::Vector3d& p) const = 0;
    virtual void Line(cv::Mat& img, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const cv::Scalar& colour, int thickness) const {
        const auto pa = Project(a), pb = Project(b);
        if (pa && pb) cv::line(img, *pa, *pb, colour, thickness, cv::LINE_AA);
    }
};

class TopView : public View {
  public:
    TopView(const Eigen::Vector3d& scanner, int size_px, double range_m)
        : scanner_(scanner),
          origin_(size_px / 2, static_cast<int>(0.85 * size_px)),
          scale_(0.8 * size_px / range_m) {}
    std::optional<cv::Point> Project(const Eigen::Vector3d& p) const override {
        const Eigen::Vector3d d = p - scanner_;
        return cv::Point(origin_.x - static_cast<int>(d.y() * scale_),
                         origin_.y - static_cast<int>(d.x() * scale_));
    }

  private:
    Eigen::Vector3d scanner_;
    cv::Point origin_;
    double scale_;
};

class PerspectiveView : public View {
  public:
    PerspectiveView(const Eigen::Vector3d& scanner, int size_px)
        : eye_(scanner + Eigen::Vector3d(-3.0, 0.0, 2.5)),
          centre_(size_px / 2, size_px / 2),
          focal_px_(0.55 * size_px) {
        forward_ = (scanner + Eigen::Vector3d(4.0, 0.0, -0.5) - eye_).normalized();
        right_ = forward_.cross(Eigen::Vector3d::UnitZ()).normalized();
        down_ = forward_.cross(right_);
    }
    std::optional<cv::Point> Project(const Eigen::Vector3d& p) const override {
        const Eigen::Vector3d d = p - eye_;
        const double depth = d.dot(forward_);
        if (depth < kNear) return std::nullopt;
        return cv::Point(centre_.x + static_cast<int>(focal_px_ * d.dot(right_) / depth),
                         centre_.y + static_cast<int>(focal_px_ * d.dot(down_) / depth));
    }
    void Line(cv::Mat& img, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const cv::Scalar& colour, int thickness) const override {
        // Clip at the near plane so that lines passing beside the camera still show.
        const double da = (a - eye_).dot(forward_), db = (b - eye_).dot(forward_);
        if (da < kNear && db < kNear) return;
        Eigen::Vector3d pa = a, pb = b;
        if (da < kNear) pa = a + (b - a) * ((kNear - da) / (db - da));
        if (db < kNear) pb = b + (a - b) * ((kNear - db) / (da - db));
        View::Line(img, pa, pb, colour, thickness);
    }

  private:
    static constexpr double kNear = 0.2;
    Eigen::Vector3d eye_, forward_, right_, down_;
    cv::Point centre_;
    double focal_px_;
};

void DrawPanel(cv::Mat& panel, const ScanProcessingResult& r, const View& view, bool draw_ceiling) {
    for (const SliceLine& line : r.lines) {
        const bool ceiling =
            line.surface >= 0 && r.surfaces[static_cast<std::size_t>(line.surface)].surface_class ==
                                     SurfaceClass::kCeiling;
        if (ceiling && !draw_ceiling) continue;
        view.Line(panel, line.start, line.end, LineColour(r, line), 1);
    }
    constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                   {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (std::size_t i = 0; i < r.objects.size(); ++i) {
        const auto corners = BoxCorners(r.objects[i].box);
        for (const auto& e : kEdges) view.Line(panel, corners[e[0]], corners[e[1]], kBox, 2);
        if (const auto label = view.Project(corners[6])) {
            cv::putText(panel, std::to_string(i), *label + cv::Point(3, -3),
                        cv::FONT_HERSHEY_SIMPLEX, 0.45, kBox, 1, cv::LINE_AA);
        }
    }
    if (const auto s = view.Project(r.scanner_level))
        cv::circle(panel, *s, 5, cv::Scalar(0, 0, 0), cv::FILLED);
}

void DrawLegend(cv::Mat& img, const ScanProcessingResult& r) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%zu lines, %zu surfaces, %zu objects; floor tilt %.2f deg",
                  r.lines.size(), r.surfaces.size(), r.objects.size(), r.floor.tilt_deg);
    cv::putText(img, buf, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    const std::pair<const char*, cv::Scalar> keys[] = {{"floor", kFloor},
                                                       {"ceiling", kCeiling},
                                                       {"wall", kWall},
                                                       {"no surface", kUnassigned},
                                                       {"object box", kBox}};
    int x = 10;
    for (const auto& [name, colour] : keys) {
        cv::rectangle(img, {x, 34}, {x + 14, 46}, colour, cv::FILLED);
        cv::putText(img, name, {x + 18, 46}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
                    cv::LINE_AA);
        x += 30 + 10 * static_cast<int>(std::string(name).size());
    }
    if (!r.ok || !r.objects_note.empty()) {
        const std::string note =
            !r.ok ? (r.errors.empty() ? "input rejected" : r.errors.front()) : r.objects_note;
        cv::putText(img, note, {10, img.rows - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kBox, 1,
                    cv::LINE_AA);
    }
}

}  // namespace

cv::Mat RenderFigure(const ScanProcessingResult& result, const ExportConfig& config) {
    const int panel_px = std::max(200, config.image_width_px / 2);
    cv::Mat image(panel_px, 2 * panel_px, CV_8UC3, kBackground);
    cv::Mat top = image(cv::Rect(0, 0, panel_px, panel_px));
    cv::Mat perspective = image(cv::Rect(panel_px, 0, panel_px, panel_px));
    DrawPanel(top, result, TopView(result.scanner_level, panel_px, config.top_view_range_m), false);
    DrawPanel(perspective, result, PerspectiveView(result.scanner_level, panel_px), true);
    cv::line(image, {panel_px, 0}, {panel_px, panel_px - 1}, cv::Scalar(0, 0, 0), 1);
    DrawLegend(image, result);
    return image;
}

std::string WriteFigure(const ScanProcessingResult& result, const std::filesystem::path& png_path,
                        const ExportConfig& config) {
    try {
        if (!cv::imwrite(png_path.string(), RenderFigure(result, config)))
            return "cannot write " + png_path.string();
    } catch (const cv::Exception& e) {
        return "cannot write " + png_path.string() + ": " + e.what();
    }
    return "";
}

}  // namespace ariadne::scan_processing
