#include "report/view3d.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "report/file_output.hpp"
#include "report/html_report.hpp"

namespace pmloci::report {

namespace fs = std::filesystem;

namespace {

/// The viewer: reads window.pmlociViewData, builds one object per layer, fits the camera, and
/// renders on demand (after each orbit/zoom and each toggle). Sets window.pmlociView.ready after
/// the first frame.
constexpr const char* kViewerScript = R"JS(// pmloci report: interactive 3-D view (three.js).
(function () {
  'use strict';
  var data = window.pmlociViewData;
  var canvas = document.getElementById('view3d-canvas');
  var controls = document.getElementById('view3d-controls');
  var renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true,
                                          preserveDrawingBuffer: true});
  var width = canvas.clientWidth, height = canvas.clientHeight;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height, false);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  var camera = new THREE.PerspectiveCamera(35, width / height, 0.1, 1e6);
  camera.up.set(0, 0, 1);  // z up, as the base frame of the mechanism
  scene.add(new THREE.AmbientLight(0xffffff, 0.5));
  var light = new THREE.DirectionalLight(0xffffff, 0.6);
  light.position.set(1, -1, 2);
  camera.add(light);
  scene.add(camera);
  var bounds = new THREE.Box3();
  var layers = [];
  data.surfaces.forEach(function (s) {
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(s.vertices, 3));
    geometry.setIndex(s.triangles);
    geometry.computeVertexNormals();
    var material = new THREE.MeshLambertMaterial({
      color: s.colour, side: THREE.DoubleSide, transparent: s.opacity < 1,
      opacity: s.opacity, depthWrite: s.opacity >= 1});
    var mesh = new THREE.Mesh(geometry, material);
    scene.add(mesh);
    bounds.expandByObject(mesh);
    layers.push({name: s.name, object: mesh});
  });
  data.lines.forEach(function (l) {
    var group = new THREE.Group();
    var material = new THREE.LineBasicMaterial({color: l.colour});
    l.polylines.forEach(function (p) {
      var geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
      group.add(new THREE.Line(geometry, material));
    });
    scene.add(group);
    layers.push({name: l.name, object: group});
  });
  function render() { renderer.render(scene, camera); }
  layers.forEach(function (layer, k) {
    var label = document.createElement('label');
    var box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = true;
    box.id = 'view3d-layer-' + k;
    box.addEventListener('change', function () {
      layer.object.visible = box.checked;
      render();
    });
    label.appendChild(box);
    label.appendChild(document.createTextNode(' ' + layer.name));
    controls.appendChild(label);
  });
  var centre = bounds.getCenter(new THREE.Vector3());
  var size = bounds.getSize(new THREE.Vector3()).length() || 1;
  camera.position.set(centre.x + 0.8 * size, centre.y - 1.3 * size, centre.z + 0.7 * size);
  camera.lookAt(centre);
  var orbit = new THREE.OrbitControls(camera, canvas);
  orbit.target.copy(centre);
  orbit.update();
  orbit.addEventListener('change', render);
  render();
  window.pmlociView = {ready: true, render: render, layers: layers};
})();
)JS";

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  // Shortest text: no trailing zeros, "-0" as "0".
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

void append_points(std::string& out, const std::vector<Eigen::Vector3d>& points, double scale) {
  out += "[";
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) out += ",";
    out += number(points[k].x() * scale) + "," + number(points[k].y() * scale) + "," +
           number(points[k].z() * scale);
  }
  out += "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '<') {
      out += "\\u003c";  // never "</script>" inside a script
      continue;
    }
    out += c;
  }
  return out + "\"";
}

const fs::path kThreeDir = PMLOCI_THREE_DIR;

}  // namespace

bool view3d_available() {
  std::error_code ec;
  return fs::is_regular_file(kThreeDir / "three.min.js", ec) &&
         fs::is_regular_file(kThreeDir / "examples/js/controls/OrbitControls.js", ec) &&
         fs::is_regular_file(PMLOCI_THREE_COPYRIGHT, ec);
}

std::string write_view3d(const std::string& dir, const std::vector<ViewSurface>& surfaces,
                         const std::vector<ViewLines>& lines, double unit_scale,
                         const std::string& unit) {
  if (!view3d_available()) {
    throw std::runtime_error("three.js not found in " + kThreeDir.string() +
                             " (Debian package libjs-three)");
  }
  std::string js = "// pmloci report: geometry of the 3-D view, lengths in " + unit +
                   ", frame of the base (z up).\nwindow.pmlociViewData = {\"unit\": " +
                   quoted(unit) + ",\n\"surfaces\": [";
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const ViewSurface& s = surfaces[k];
    js += std::string(k > 0 ? ",\n" : "\n") + "{\"name\": " + quoted(s.name) +
          ", \"colour\": " + quoted(s.colour) + ", \"opacity\": " + number(s.opacity) +
          ",\n\"vertices\": ";
    append_points(js, s.mesh.vertices, unit_scale);
    js += ",\n\"triangles\": [";
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
      const auto& tri = s.mesh.triangles[t];
      js += (t > 0 ? "," : "") + std::to_string(tri[0]) + "," + std::to_string(tri[1]) + "," +
            std::to_string(tri[2]);
    }
    js += "]}";
  }
  js += "],\n\"lines\": [";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const ViewLines& l = lines[k];
    js += std::string(k > 0 ? ",\n" : "\n") + "{\"name\": " + quoted(l.name) +
          ", \"colour\": " + quoted(l.colour) + ", \"polylines\": [";
    for (std::size_t p = 0; p < l.polylines.size(); ++p) {
      if (p > 0) js += ",";
      append_points(js, l.polylines[p], unit_scale);
    }
    js += "]}";
  }
  js += "]};\n";
  write_file_atomically((fs::path(dir) / "view3d_data.js").string(), js);
  write_file_atomically((fs::path(dir) / "view3d.js").string(), kViewerScript);
  std::error_code ec;
  fs::create_directory(fs::path(dir) / "three", ec);
  if (ec) {
    throw OutputError((fs::path(dir) / "three").string() + ": cannot create directory: " +
                      ec.message());
  }
  copy_file((kThreeDir / "three.min.js").string(), (fs::path(dir) / "three/three.min.js").string());
  copy_file((kThreeDir / "examples/js/controls/OrbitControls.js").string(),
            (fs::path(dir) / "three/OrbitControls.js").string());
  copy_file(PMLOCI_THREE_COPYRIGHT, (fs::path(dir) / "three/LICENSE").string());
  return "<div id=\"view3d\">\n"
         "<canvas id=\"view3d-canvas\" style=\"width:100%;height:640px;"
         "border:1px solid #ccc\"></canvas>\n"
         "<div id=\"view3d-controls\" style=\"display:flex;gap:1.5em;flex-wrap:wrap\"></div>\n"
         "<p>Drag to rotate, wheel to zoom, right-drag to pan; the check boxes turn each layer "
         "on and off. Lengths in " + html_escape(unit) + ", frame of the base, z up. three.js "
         "(libjs-three, MIT licence: <a href=\"three/LICENSE\">three/LICENSE</a>).</p>\n"
         "<script src=\"three/three.min.js\"></script>\n"
         "<script src=\"three/OrbitControls.js\"></script>\n"
         "<script src=\"view3d_data.js\"></script>\n"
         "<script src=\"view3d.js\"></script>\n"
         "</div>\n";
}

}  // namespace pmloci::report
