// Two three.js views (input, output) that share one camera, so orbiting, zooming or panning in
// either moves both. Each view has its own renderer and scene; an OrbitControls on each canvas
// drives the shared camera around a shared target, and every change redraws both views.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { buildFeatureLines } from './features.js';
import { buildSurface, buildWireframe, paintSurface } from './meshgeom.js';

const BACKGROUND = 0xffffff;
const SURFACE_COLOUR = 0xb8c4d6;

class View {
  constructor(canvas, camera, onChange) {
    this.canvas = canvas;
    // preserveDrawingBuffer keeps the last frame readable (tests and screenshots read pixels).
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.4));
    this.light = new THREE.DirectionalLight(0xffffff, 1.6);
    this.scene.add(this.light, this.light.target);
    this.controls = new OrbitControls(camera, canvas);
    this.controls.listenToKeyEvents(canvas);
    this.controls.addEventListener('change', onChange);
    this.mesh = null;
    this.features = null;
  }

  /** Feature lines over this view's mesh (null removes them). */
  showFeatures(lines) {
    if (this.features) {
      this.scene.remove(this.features);
      this.features.geometry.dispose();
      this.features.material.dispose();
      for (const child of this.features.children) {
        child.geometry.dispose();
        child.material.dispose();
      }
    }
    this.features = lines;
    if (lines) this.scene.add(lines);
  }

  show(mesh) {
    this.clear();
    this.mesh = mesh;
    this.scene.add(mesh.surface, mesh.wireframe);
  }

  clear() {
    if (!this.mesh) return;
    this.scene.remove(this.mesh.surface, this.mesh.wireframe);
    for (const object of [this.mesh.surface, this.mesh.wireframe]) {
      object.geometry.dispose();
      object.material.dispose();
    }
    this.mesh = null;
  }

  render(camera, target) {
    if (this.features) this.renderer.getDrawingBufferSize(this.features.material.resolution);
    // A head light: shading follows the viewer, so no side of the model is ever black.
    this.light.position.copy(camera.position);
    this.light.target.position.copy(target);
    this.renderer.render(this.scene, camera);
  }
}

/** The pair of linked views. */
export class Viewer {
  constructor(inputCanvas, outputCanvas) {
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
    this.camera.position.set(0, 0, 5);
    const redraw = () => this.requestRender();
    this.views = [new View(inputCanvas, this.camera, redraw), new View(outputCanvas, this.camera, redraw)];
    // One target object for both controls: panning in one view pans the other.
    this.target = this.views[0].controls.target;
    this.views[1].controls.target = this.target;
    this.wireframe = true;
    this.angleColours = false;
    this.pending = false;
    new ResizeObserver(() => this.resize()).observe(inputCanvas.parentElement);
    new ResizeObserver(() => this.resize()).observe(outputCanvas.parentElement);
    this.resize();
  }

  /** Shows a mesh `{ positions, faces, minAngles }` in view 0 (input) or 1 (output). */
  setMesh(which, { positions, faces, minAngles }) {
    const surface = buildSurface(positions, faces, minAngles, SURFACE_COLOUR);
    const wireframe = buildWireframe(positions, faces);
    wireframe.visible = this.wireframe;
    paintSurface(surface, this.angleColours);
    this.views[which].show({ surface, wireframe });
    this.requestRender();
  }

  clearMesh(which) {
    this.views[which].clear();
    if (which === 0) this.views[0].showFeatures(null);
    this.requestRender();
  }

  /** Draws the input's feature edges (`{ edges, edgeKinds }` of inspect) over view 0; null clears. */
  setFeatures(positions, features) {
    const lines = features ? buildFeatureLines(positions, features) : null;
    if (lines) lines.visible = this.featuresVisible ?? true;
    this.views[0].showFeatures(lines);
    this.requestRender();
  }

  setFeaturesVisible(on) {
    this.featuresVisible = on;
    if (this.views[0].features) this.views[0].features.visible = on;
    this.requestRender();
  }

  setWireframe(on) {
    this.wireframe = on;
    for (const view of this.views) if (view.mesh) view.mesh.wireframe.visible = on;
    this.requestRender();
  }

  setAngleColours(on) {
    this.angleColours = on;
    for (const view of this.views) if (view.mesh) paintSurface(view.mesh.surface, on);
    this.requestRender();
  }

  /** Points the shared camera at the bounding sphere of the input (or, without one, the output). */
  fit() {
    // Not the union: the output shown may still be that of the previous, differently sized model.
    const shown = this.views.find((view) => view.mesh);
    if (!shown) return;
    const box = new THREE.Box3().setFromObject(shown.mesh.surface);
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const radius = Math.max(sphere.radius, 1e-9);
    const fov = (this.camera.fov * Math.PI) / 180;
    const distance = (radius / Math.sin(fov / 2)) * 1.05 / Math.min(1, this.camera.aspect);
    const direction = new THREE.Vector3(0.35, 0.25, 1).normalize();
    this.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    for (const view of this.views) view.controls.update();
    this.requestRender();
  }

  resize() {
    for (const view of this.views) {
      const { clientWidth: w, clientHeight: h } = view.canvas.parentElement;
      if (w > 0 && h > 0) view.renderer.setSize(w, h, false);
    }
    const { clientWidth: w, clientHeight: h } = this.views[0].canvas.parentElement;
    if (w > 0 && h > 0) {
      this.camera.aspect = w / h;
      this.camera.updateProjectionMatrix();
    }
    this.requestRender();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      for (const view of this.views) view.render(this.camera, this.target);
    });
  }
}
