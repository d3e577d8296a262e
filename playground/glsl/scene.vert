#version 300 es
// Every scene and debug program shares this vertex shader and its attribute locations, so one
// vertex array per part serves them all.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 uViewProj;
out vec3 vPos;
out vec3 vNormal;
void main() {
  vPos = position;
  vNormal = normal;
  gl_Position = uViewProj * vec4(position, 1.0);
}
