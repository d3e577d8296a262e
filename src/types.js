// The types an application writes down, by name (README "Types"). src/index.js re-exports this
// module with `export *`, so `import type { LightSpec } from 'webgl-clustered-lights'` works in
// TypeScript; at run time the module is empty. The object's own type is inferred from
// createClusteredLighting, so the published type and the implementation cannot drift apart.

/** A light as setLights()/setLight() take it (README "The object"). @typedef {import('./lights.js').LightSpec} LightSpec */
/** The options of createClusteredLighting(); DEFAULT_OPTIONS holds every default. @typedef {import('./options.js').ClusteredLightingOptions} ClusteredLightingOptions */
/** What update() takes: view, projection, optional near/far and depth. @typedef {import('./frame.js').Camera} Camera */
/** The object createClusteredLighting() returns; its read-only facts are `readonly`. @typedef {ReturnType<typeof import('./clusteredLighting.js').createClusteredLighting>} ClusteredLighting */
/** `cl.info`: mask format and self-test, grid, bytes of every GPU structure, device limits. @typedef {ClusteredLighting['info']} ClusteredLightingInfo */
/** The scene depth update() reads with depthCulling (camera.depth), as depthPrepass() returns it. @typedef {import('../passes/depthBounds.js').DepthInput} DepthInput */
/** What useGpuLights() takes: a texture or a buffer in the store layout, and the light count. @typedef {NonNullable<Parameters<ClusteredLighting['useGpuLights']>[0]>} GpuLights */
/** createForwardProgram()'s result: `.program`/`.programInfo` of the variant for the last frame. @typedef {ReturnType<ClusteredLighting['createForwardProgram']>} ForwardProgram */
/** What readClusters() resolves to: per-cluster counts and lists, `stats`, the grid. @typedef {Awaited<ReturnType<ClusteredLighting['readClusters']>>} ClusterReadback */
/** readClusters().stats: means, p99, maximum, overflowed clusters, light-cluster pairs. @typedef {ClusterReadback['stats']} ClusterStats */
/** `cl.gpuTimes` when not null: GPU milliseconds per pass and their total. @typedef {NonNullable<ClusteredLighting['gpuTimes']>} GpuTimes */
/** `cl.features`: what the last frame's scene needs from the forward shader. @typedef {ClusteredLighting['features']} ShaderFeatures */
/** `cl.uniforms`: the chunk's uniform values and textures, for twgl.setUniforms or your own binder. @typedef {ClusteredLighting['uniforms']} ChunkUniforms */
/** The mask format in use: 'float' (RGBA32F, 96 lights a texel) or 'rgba8' (32 a texel). @typedef {import('../passes/layout.js').MaskFormat} MaskFormat */

export {};
