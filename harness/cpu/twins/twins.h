#pragma once
// Every twin, one per GLSL file (each defined in the .cpp named after it);
// twin_registry.h finds them by file name.
#include "cpu/twins/glsl.h"
#include "cpu/twins/twin.h"

namespace sheen::cpu {

extern const VertexTwin kTorusVert;           // glsl/torus.vert
extern const FragmentTwin kRed00;             // glsl/00_red.frag
extern const FragmentTwin kDecal01;           // glsl/01_decal.frag
extern const FragmentTwin kDiffuse02;         // glsl/02_diffuse.frag
extern const FragmentTwin kBumpDiffuse03;     // glsl/03_bump_diffuse.frag
extern const FragmentTwin kSpecular04;        // glsl/04_specular.frag
extern const FragmentTwin kDiffspec05;        // glsl/05_diffspec.frag
extern const FragmentTwin kBumpLit06;         // glsl/06_bump_lit.frag
extern const FragmentTwin kReflection07;      // glsl/07_reflection.frag
extern const FragmentTwin kBumpReflection08;  // glsl/08_bump_reflection.frag
extern const FragmentTwin kCombo09;           // glsl/09_combo.frag

// The internal programs of harness/gl/internal_shaders.h.
extern const VertexTwin kBackdropVert;
extern const FragmentTwin kBackdropFrag;
extern const VertexTwin kMarkerVert;
extern const FragmentTwin kMarkerFrag;

}  // namespace sheen::cpu
