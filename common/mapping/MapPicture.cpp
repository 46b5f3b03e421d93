#include "mapping/MapPicture.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace ariadne::mapping {
namespace {

/// Map frame (m, y north) to picture coordinates (x right, y down).
struct Frame {
    Eigen::Vector2d min = Eigen::Vector2d::Zero();
    Eigen::Vector2d max = Eigen::Vector2d::Ones();
    double scale = 50.0;
    double margin = 0.5;

    double Width() const { return (max.x() - min.x() + 2.0 * margin) * scale; }
    double Height() const { return (max.y() - min.y() + 2.0 * margin) * scale; }
    Eigen::Vector2d ToPicture(const Eigen::Vector2d& p) const {
        return {(p.x() - min.x() + margin) * scale, (max.y() - p.y() + margin) * scale};
    }
};

Frame MakeFrame(const SliceMap& map, const std::vector<SliceViewpoint>& viewpoints,
                const PictureOverlay& overlay, const PictureOptions& options) {
    Eigen::AlignedBox2d box;
    for (const auto& polygon : map.polygons) {
        for (const auto& v : polygon.outer.vertices) box.extend(v);
    }
    for (const auto& p : overlay.points_m) box.extend(p);
    for (const auto& l : overlay.lines) box.extend(l.a_m).extend(l.b_m);
    for (const auto& v : viewpoints) box.extend(v.position_m);
    if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
    Frame f;
    f.min = box.min();
    f.max = box.max();
    f.scale = options.pixels_per_m;
    f.margin = options.margin_m;
    return f;
}

std::string Num(double v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << v;
    return s.str();
}

std::string SvgPath(const geometry::LabeledPolygon& polygon, const Frame& f) {
    std::string d;
    const auto ring = [&](const geometry::LabeledRing& r) {
        for (std::size_t i = 0; i < r.vertices.size(); ++i) {
            const Eigen::Vector2d p = f.ToPicture(r.vertices[i]);
            d += i == 0 ? 'M' : 'L';
            d.append(Num(p.x())).append(",").append(Num(p.y())).append(" ");
        }
        d += "Z ";
    };
    ring(polygon.outer);
    for (const auto& hole : polygon.holes) ring(hole);
    return d;
}

std::string SvgLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Frame& f,
                    const std::string& style) {
    const Eigen::Vector2d p = f.ToPicture(a), q = f.ToPicture(b);
    return "<line x1=\"" + Num(p.x()) + "\" y1=\"" + Num(p.y()) + "\" x2=\"" + Num(q.x()) +
           "\" y2=\"" + Num(q.y()) + "\" " + style + "/>\n";
}

std::string SvgCircle(const Eigen::Vector2d& c, double r, const Frame& f,
                      const std::string& style) {
    const Eigen::Vector2d p = f.ToPicture(c);
    return "<circle cx=\"" + Num(p.x()) + "\" cy=\"" + Num(p.y()) + "\" r=\"" + Num(r) + "\" " +
           style + "/>\n";
}

cv::Point Pixel(const Eigen::Vector2d& p, const Frame& f) {
    const Eigen::Vector2d q = f.ToPicture(p);
    return {static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))};
}

void DashedLine(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Frame& f,
                const cv::Scalar& colour) {
    const Eigen::Vector2d p = f.ToPicture(a), q = f.ToPicture(b);
    const double length = (q - p).norm();
    const double dash = 6.0, period = 10.0;
    for (double s = 0.0; s < length; s += period) {
        const Eigen::Vector2d u = p + (q - p) * (s / length);
        const Eigen::Vector2d v = p + (q - p) * (std::min(s + dash, length) / length);
        cv::line(
            image,
            cv::Point(static_cast<int>(std::lround(u.x())), static_cast<int>(std::lround(u.y()))),
            cv::Point(static_cast<int>(std::lround(v.x())), static_cast<int>(std::lround(v.y()))),
            colour, 2, cv::LINE_AA);
    }
}

}  // namespace

std::string RenderSvg(const SliceMap& map, const std::vector<SliceViewpoint>& viewpoints,
                      const PictureOptions& options, const PictureOverlay& overlay) {
    const Frame f = MakeFrame(map, viewpoints, overlay, options);
    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Num(f.Width()) + "\" height=\"" +
           Num(f.Height()) + "\" viewBox=\"0 0 " + Num(f.Width()) + " " + Num(f.Height()) + "\">\n";
    svg += "<title>Ariadne map, slice at " + Num(map.spec.height_m) + " m</title>\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    for (const auto& polygon : map.polygons) {
        svg += "<path d=\"" + SvgPath(polygon, f) + "\" fill=\"#dddddd\" fill-rule=\"evenodd\"/>\n";
    }
    for (const auto& e : Edges(map)) {
        svg += e.label == geometry::EdgeLabel::kSeen
                   ? SvgLine(e.a, e.b, f,
                             "stroke=\"black\" stroke-width=\"2.5\" stroke-linecap=\"round\"")
                   : SvgLine(e.a, e.b, f,
                             "stroke=\"#d62728\" stroke-width=\"1.5\" stroke-dasharray=\"6,4\"");
    }
    for (const auto& p : overlay.points_m) svg += SvgCircle(p, 1.2, f, "fill=\"#1f77b4\"");
    for (const auto& l : overlay.lines) {
        svg += l.IsPoint() ? SvgCircle(l.a_m, 4.0, f,
                                       "fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"1.5\"")
                           : SvgLine(l.a_m, l.b_m, f, "stroke=\"#2ca02c\" stroke-width=\"1.5\"");
    }
    for (const auto& v : viewpoints) {
        svg += SvgCircle(v.position_m, 5.0, f, "fill=\"#ff7f0e\" stroke=\"black\"");
        const Eigen::Vector2d tip =
            v.position_m +
            (12.0 / f.scale) * Eigen::Vector2d(std::cos(v.heading_rad), std::sin(v.heading_rad));
        svg += SvgLine(v.position_m, tip, f, "stroke=\"black\" stroke-width=\"2\"");
    }
    svg += "</svg>\n";
    return svg;
}

cv::Mat RenderImage(const SliceMap& map, const std::vector<SliceViewpoint>& viewpoints,
                    const PictureOptions& options, const PictureOverlay& overlay) {
    Frame f = MakeFrame(map, viewpoints, overlay, options);
    const double largest = std::max(f.Width(), f.Height());
    if (largest > options.max_size_px) f.scale *= options.max_size_px / largest;
    cv::Mat image(std::max(1, static_cast<int>(std::ceil(f.Height()))),
                  std::max(1, static_cast<int>(std::ceil(f.Width()))), CV_8UC3,
                  cv::Scalar(255, 255, 255));
    for (const auto& polygon : map.polygons) {
        std::vector<std::vector<cv::Point>> rings;
        const auto add = [&](const geometry::LabeledRing& r) {
            auto& out = rings.emplace_back();
            for (const auto& v : r.vertices) out.push_back(Pixel(v, f));
        };
        add(polygon.outer);
        for (const auto& hole : polygon.holes) add(hole);
        cv::fillPoly(image, rings, cv::Scalar(221, 221, 221), cv::LINE_AA);
    }
    for (const auto& e : Edges(map)) {
        if (e.label == geometry::EdgeLabel::kSeen) {
            cv::line(image, Pixel(e.a, f), Pixel(e.b, f), cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
        } else {
            DashedLine(image, e.a, e.b, f, cv::Scalar(40, 39, 214));
        }
    }
    for (const auto& p : overlay.points_m)
        cv::circle(image, Pixel(p, f), 1, cv::Scalar(180, 119, 31), -1);
    for (const auto& l : overlay.lines) {
        if (l.IsPoint()) {
            cv::circle(image, Pixel(l.a_m, f), 4, cv::Scalar(44, 160, 44), 1, cv::LINE_AA);
        } else {
            cv::line(image, Pixel(l.a_m, f), Pixel(l.b_m, f), cv::Scalar(44, 160, 44), 1,
                     cv::LINE_AA);
        }
    }
    for (const auto& v : viewpoints) {
        cv::circle(image, Pixel(v.position_m, f), 5, cv::Scalar(14, 127, 255), -1, cv::LINE_AA);
        const Eigen::Vector2d tip =
            v.position_m +
            (12.0 / f.scale) * Eigen::Vector2d(std::cos(v.heading_rad), std::sin(v.heading_rad));
        cv::line(image, Pixel(v.position_m, f), Pixel(tip, f), cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    }
    return image;
}

std::string WriteTextFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return path.string() + ": cannot open for writing";
    out << text;
    out.close();
    return out ? std::string() : path.string() + ": write failed";
}

std::string WritePng(const std::filesystem::path& path, const cv::Mat& image) {
    std::vector<unsigned char> png;
    if (image.empty() || !cv::imencode(".png", image, png))
        return path.string() + ": PNG encoding failed";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return path.string() + ": cannot open for writing";
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    return out ? std::string() : path.string() + ": write failed";
}

}  // namespace ariadne::mapping
