// Pictures without matplotlib: the renderer's Canvas (filled shapes, lines,
// its 5×7 font, PNG files) for plots such as traction.sweep's, and numpy
// images (a pixel observation) written as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "traction/render/canvas.hpp"
#include "traction/render/image.hpp"

namespace py = pybind11;

namespace traction::python {

namespace {

using render::Canvas;
using render::PointF;
using render::Rgba;

Rgba colour(const std::vector<int>& c) {
    if (c.size() != 3 && c.size() != 4) throw py::value_error("a colour is (r, g, b) or (r, g, b, a), 0..255");
    auto u = [](int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); };
    return Rgba(u(c[0]), u(c[1]), u(c[2]), c.size() == 4 ? u(c[3]) : 255);
}

std::vector<PointF> points(const std::vector<std::pair<double, double>>& p) {
    std::vector<PointF> out;
    out.reserve(p.size());
    for (const auto& q : p) out.push_back({static_cast<float>(q.first), static_cast<float>(q.second)});
    return out;
}

}  // namespace

void bindPictures(py::module_& m) {
    py::class_<Canvas>(m, "Canvas",
                       "An offscreen picture (the renderer's canvas): pixels, x right and y down from the "
                       "top-left corner; colours (r, g, b[, a]) 0..255.")
        .def(py::init([](int w, int h, const std::vector<int>& bg) { return new Canvas(w, h, colour(bg).rgb()); }),
             py::arg("width"), py::arg("height"), py::arg("background") = std::vector<int>{255, 255, 255})
        .def_property_readonly("width", &Canvas::width)
        .def_property_readonly("height", &Canvas::height)
        .def("fill_rect",
             [](Canvas& c, int x, int y, int w, int h, const std::vector<int>& col) {
                 c.fillRect(render::RectI{x, y, w, h}, colour(col));
             },
             py::arg("x"), py::arg("y"), py::arg("w"), py::arg("h"), py::arg("colour"))
        .def("line",
             [](Canvas& c, std::pair<double, double> a, std::pair<double, double> b, double width,
                const std::vector<int>& col) {
                 c.line({static_cast<float>(a.first), static_cast<float>(a.second)},
                        {static_cast<float>(b.first), static_cast<float>(b.second)}, static_cast<float>(width),
                        colour(col));
             },
             py::arg("a"), py::arg("b"), py::arg("width"), py::arg("colour"))
        .def("polyline",
             [](Canvas& c, const std::vector<std::pair<double, double>>& p, double width, const std::vector<int>& col) {
                 c.polyline(points(p), static_cast<float>(width), colour(col));
             },
             py::arg("points"), py::arg("width"), py::arg("colour"))
        .def("fill_circle",
             [](Canvas& c, std::pair<double, double> p, double r, const std::vector<int>& col) {
                 c.fillCircle({static_cast<float>(p.first), static_cast<float>(p.second)}, static_cast<float>(r),
                              colour(col));
             },
             py::arg("center"), py::arg("radius"), py::arg("colour"))
        .def("text",
             [](Canvas& c, int x, int y, const std::string& s, const std::vector<int>& col, int scale) {
                 c.text(x, y, s, colour(col), scale);
             },
             py::arg("x"), py::arg("y"), py::arg("text"), py::arg("colour"), py::arg("scale") = 1,
             "Text in the 5x7 pixel font (drawn upper case), its top-left corner at (x, y).")
        .def_static("text_width", &Canvas::textWidth, py::arg("text"), py::arg("scale") = 1)
        .def_static("text_height", &Canvas::textHeight, py::arg("scale") = 1)
        .def("save_png", [](const Canvas& c, const std::string& path) { c.savePng(path); }, py::arg("path"))
        .def("to_array",
             [](const Canvas& c) {
                 const render::Image img = c.image();
                 py::array_t<std::uint8_t> a({img.height, img.width, 3});
                 auto* out = a.mutable_data();
                 for (std::size_t i = 0; i < img.pixels.size(); ++i) {
                     out[3 * i] = img.pixels[i].r;
                     out[3 * i + 1] = img.pixels[i].g;
                     out[3 * i + 2] = img.pixels[i].b;
                 }
                 return a;
             },
             "The pixels as an (height, width, 3) uint8 array.");

    m.def("save_png",
          [](const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a, const std::string& path) {
              if (a.ndim() != 3 || a.shape(2) != 3) throw py::value_error("save_png: an (height, width, 3) uint8 array");
              render::Image img;
              img.height = static_cast<int>(a.shape(0));
              img.width = static_cast<int>(a.shape(1));
              img.pixels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
              const auto* p = a.data();
              for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = Rgb{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
              render::savePng(img, path);
          },
          py::arg("image"), py::arg("path"), "Writes an (height, width, 3) uint8 array (a pixel observation) as PNG.");
}

}  // namespace traction::python
