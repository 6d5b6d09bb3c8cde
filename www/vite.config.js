// Vite config of the page: root is this folder, the package comes from ../pkg (built by
// `npm run build`), the dev server and `vite preview` listen on PORT (default 8080).
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const here = (path) => fileURLToPath(new URL(path, import.meta.url));
const port = Number(process.env.PORT) || 8080;

export default defineConfig({
  root: here('.'),
  base: './',
  resolve: { alias: { 'delaunay-remesh': here('../pkg') } },
  // Pre-bundling would move the wasm-bindgen glue away from its .wasm file.
  optimizeDeps: { exclude: ['delaunay-remesh'] },
  server: { port, host: 'localhost', fs: { allow: [here('..')] } },
  preview: { port, host: 'localhost' },
  worker: { format: 'es' },
  build: { outDir: here('../dist'), emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 1000 },
});
