import { defineConfig } from "vite";

// Relative base so the built page works from any path (the `boil view`
// server, a file share, a static host). Shaders are imported with `?raw`.
export default defineConfig({
  base: "./",
  build: { target: "es2022", outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 1200 },
  server: { host: "127.0.0.1" },
});
