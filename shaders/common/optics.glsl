// Smooth-interface optics, as engine/src/math/optics.hpp (the CPU reference): GLSL's
// reflect/refract give the directions; these add the exact dielectric Fresnel term and
// the per-channel IORs of KHR_materials_dispersion.
#ifndef PRISM_OPTICS_GLSL
#define PRISM_OPTICS_GLSL

// Unpolarized reflectance for light arriving at cos(i) from the side of index n1, eta =
// n1 / n2; 1 under total internal reflection.
float fresnelDielectric(float cosIncident, float eta) {
  const float cosI = clamp(cosIncident, 0.0, 1.0);
  const float sin2T = eta * eta * (1.0 - cosI * cosI);
  if (sin2T >= 1.0) return 1.0;
  const float cosT = sqrt(1.0 - sin2T);
  const float rs = (eta * cosI - cosT) / (eta * cosI + cosT);
  const float rp = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// (red, green, blue) IORs: n_F - n_C = (ior - 1) dispersion / 20, centred on ior.
vec3 dispersionIors(float ior, float dispersion) {
  const float halfSpread = (ior - 1.0) * dispersion / 40.0;
  return vec3(ior - halfSpread, ior, ior + halfSpread);
}

#endif
