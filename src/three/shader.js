// The GLSL that makes a three.js lit material shade the clustered lights. Three edits of the
// material's fragment template, made in onBeforeCompile before three.js resolves its #includes:
//   1. the module's forward chunk (cl.glsl) at the very top, before three.js's own chunks, so
//      none of three.js's macros (PI, saturate, ...) rewrites its functions (the walk below,
//      CL_FOR_EACH_LIGHT, expands where it is used, after them: its body names only the chunk's
//      cl* functions, clW* locals and ClCell fields, none of which three.js r187 defines);
//   2. after #include <lights_pars_begin> (IncidentLight, getDistanceAttenuation and
//      getSpotAttenuation exist from there on): clThreeDirect(), which turns light i of the store
//      into three.js's IncidentLight exactly as getPointLightInfo / getSpotLightInfo do;
//   3. #include <lights_fragment_begin> inlined, with the loop over the fragment's cluster
//      walked right after `IncidentLight directLight;`: before three.js's own lights, in the
//      place of its point lights, through three.js's own RE_Direct. The multiple-scattering
//      compensation of direct light (r187's STANDARD block) is computed when only clustered
//      lights exist too: RE_Direct_Physical multiplies by it.
// Every anchor must occur exactly once; otherwise compilation stops with an error that names
// the anchor (a three.js release whose templates changed, or another patch that removed it).

/** Uniforms of the adapter's own, beside the chunk's (cl.uniforms). */
export const THREE_UNIFORMS = Object.freeze({
  /** lights' space (world minus origin) -> view space of the update() camera, mat4 */
  lightsToView: 'clThreeLightsToView',
  /** view space -> lights' space, mat4 */
  viewToLights: 'clThreeViewToLights',
  /** lights shaded, int (the brute-force loop's bound) */
  count: 'clThreeCount',
});

// Light i as three.js's IncidentLight at a view-space point: the code of getPointLightInfo and
// getSpotLightInfo (lights_pars_begin), with the light's data fetched from the store instead of
// a uniform array. radiance = colour * intensity is three.js's light colour uniform, range its
// `distance`, decay 2; a spot's cosOuter / cosInner are its coneCos / penumbraCos. three.js's
// spot direction points from the target to the light: the store's axis negated.
const DIRECT = /* glsl */ `
uniform mat4 ${THREE_UNIFORMS.lightsToView};
uniform mat4 ${THREE_UNIFORMS.viewToLights};
uniform int ${THREE_UNIFORMS.count};

void clThreeDirect( const in int i, const in vec3 geometryPosition, out IncidentLight light ) {
	ClLight L = clFetchLight( i );
	vec3 lVector = ( ${THREE_UNIFORMS.lightsToView} * vec4( L.position, 1.0 ) ).xyz - geometryPosition;
	light.direction = normalize( lVector );
	float lightDistance = length( lVector );
	if ( clIsSpot( L.cosOuter ) ) {
		vec3 toLight = - normalize( mat3( ${THREE_UNIFORMS.lightsToView} ) * L.direction );
		float spotAttenuation = getSpotAttenuation( L.cosOuter, L.cosInner, dot( light.direction, toLight ) );
		if ( spotAttenuation > 0.0 ) {
			light.color = L.radiance * spotAttenuation;
			light.color *= getDistanceAttenuation( lightDistance, L.range, 2.0 );
			light.visible = ( light.color != vec3( 0.0 ) );
		} else {
			light.color = vec3( 0.0 );
			light.visible = false;
		}
	} else {
		light.color = L.radiance * getDistanceAttenuation( lightDistance, L.range, 2.0 );
		light.visible = ( light.color != vec3( 0.0 ) );
	}
}
`;

// The loop, inside lights_fragment_begin. A light that does not reach the fragment is skipped
// (three.js would add its exact zero), so the clustered sum and the brute-force sum
// (CL_THREE_ALL) perform the same additions in the same order: ascending places in the light
// store (src/lightStore.js). The cluster's lights through the chunk's CL_FOR_EACH_LIGHT (plain
// loops), not the clBegin/clNext cursor, whose copying in and out of every call cost SwiftShader
// more than the lighting (glsl/clustered.glsl).
const LOOP = /* glsl */ `
#if defined( RE_Direct )
	{
		vec3 clThreePosition = ( ${THREE_UNIFORMS.viewToLights} * vec4( geometryPosition, 1.0 ) ).xyz;
	// light i through three.js's own RE_Direct (one line: a backslash-newline here would be a JS line continuation)
	#define CL_THREE_VISIT( i ) clThreeDirect( i, geometryPosition, directLight ); if ( directLight.visible ) RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	#if CL_THREE_ALL
		for ( int clI = 0; clI < ${THREE_UNIFORMS.count}; clI ++ ) { CL_THREE_VISIT( clI ) }
	#else
		CL_FOR_EACH_LIGHT( gl_FragCoord.xy, clThreePosition, clI, CL_THREE_VISIT( clI ) )
	#endif
	}
#endif
`;

const ANCHORS = Object.freeze({
  pars: '#include <lights_pars_begin>',
  begin: '#include <lights_fragment_begin>',
  incident: 'IncidentLight directLight;',
  multiScattering: '#if ( NUM_SUN_LIGHTS > 0 || NUM_DIR_LIGHTS > 0 || NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0 )',
});

/**
 * Replace the one occurrence of `anchor` in `text`, or throw naming it.
 * @param {string} text @param {string} anchor @param {string} by @param {string} where
 */
function replaceOnce(text, anchor, by, where) {
  const at = text.indexOf(anchor);
  if (at < 0 || text.indexOf(anchor, at + anchor.length) >= 0) {
    throw new Error(`webgl-clustered-lights/three: ${where} must contain "${anchor}" exactly once (found ${at < 0 ? 'none' : 'more'}); ` +
      'this adapter patches the templates of three.js r187 (another onBeforeCompile that rewrites them runs before ours?)');
  }
  return text.slice(0, at) + by + text.slice(at + anchor.length);
}

/**
 * The patched fragment template of a lit three.js material.
 * @param {string} fragmentShader the template as onBeforeCompile hands it over
 * @param {string} lightsFragmentBegin three.js's ShaderChunk.lights_fragment_begin
 * @param {string} chunk the module's forward chunk (cl.glsl)
 * @param {boolean} all the brute-force loop over every light instead of the cluster's list
 * @returns {string}
 */
export function patchFragment(fragmentShader, lightsFragmentBegin, chunk, all) {
  let begin = replaceOnce(lightsFragmentBegin, ANCHORS.incident, `${ANCHORS.incident}\n${LOOP}`, 'ShaderChunk.lights_fragment_begin');
  begin = replaceOnce(begin, ANCHORS.multiScattering, `${ANCHORS.multiScattering.slice(0, -1)} || 1 )`, 'ShaderChunk.lights_fragment_begin');
  let fs = replaceOnce(fragmentShader, ANCHORS.pars, `${ANCHORS.pars}\n${DIRECT}`, 'the fragment shader');
  fs = replaceOnce(fs, ANCHORS.begin, begin, 'the fragment shader');
  return `#define CL_THREE_ALL ${all ? 1 : 0}\n${chunk}\n${fs}`;
}

/**
 * A short digest of a string (FNV-1a, 32 bits), for program cache keys.
 * @param {string} s
 */
export function digest(s) {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193);
  return (h >>> 0).toString(36);
}
