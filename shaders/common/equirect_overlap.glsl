// Exact-overlap resampling of an equirect image onto a cube texel: the integral of the
// source's radiance over the texel's region of the sphere, each source pixel weighted by
// the solid angle it shares with the texel, so a small sun keeps all of its energy
// wherever it falls.
//
// In (psi, y) = (longitude, cos(colatitude)) solid angle is area (d omega = d psi dy) and
// every source pixel is an axis-aligned rectangle. With G(psi, y) the integral of L up its
// column from y_ref, Green's theorem turns the texel's integral into a loop integral over
// its four edges: integral of L dA = -loop integral of G d psi. Each edge is a great-circle
// arc, split where it crosses pixel columns (meridian half-planes) and rows (cones of
// constant y); on each piece G is linear in y and the rest is smooth (3-point Gauss).
// G is measured from the texel's own centre (a per-column constant does not change a
// loop integral that does not wind around a pole), or from the pole for the texels at a
// pole, so a bright sun elsewhere in a column costs no precision.
#ifndef PRISM_EQUIRECT_OVERLAP_GLSL
#define PRISM_EQUIRECT_OVERLAP_GLSL

const float kTwoPi = 6.28318530717958647692;

float longitudeOf(vec3 d) { return atan(d.x, -d.z); }  // psi in (-pi, pi]: u = psi / 2pi + 1/2

const float kGaussNodes[3] = {0.11270166537925831, 0.5, 0.88729833462074169};  // on [0, 1]
const float kGaussWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// The plane of the half-meridian at longitude psiB: its normal . d = sin(psi - psiB) |d.xz|.
vec3 meridianNormal(float psiB) { return vec3(cos(psiB), 0.0, sin(psiB)); }
float columnLongitude(int column, int columns) { return kTwoPi * float(column) / float(columns) - kPi; }

// The s in (after, 1] where a + s e crosses the half-meridian at longitude psiB (2: none).
float meridianCrossing(vec3 a, vec3 e, float psiB, float after) {
  const vec3 m = meridianNormal(psiB);
  const float along = dot(m, e);
  if (abs(along) < 1e-20) return 2.0;
  const float s = -dot(m, a) / along;
  if (!(s > after && s <= 1.0)) return 2.0;
  const vec3 p = a + s * e;
  return p.x * sin(psiB) - p.z * cos(psiB) > 0.0 ? s : 2.0;  // the half-plane, not its opposite
}

// The first s in (after, 1] where the direction of a + s e has y = yB (2: none).
float coneCrossing(vec3 a, vec3 e, float yB, float after) {
  const float y2 = yB * yB;
  const float qa = e.y * e.y - y2 * dot(e, e);
  const float qb = 2.0 * (a.y * e.y - y2 * dot(a, e));
  const float qc = a.y * a.y - y2 * dot(a, a);
  float roots[2] = {2.0, 2.0};
  if (abs(qa) < 1e-12) {
    if (abs(qb) > 1e-20) roots[0] = -qc / qb;
  } else {
    const float disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return 2.0;
    const float q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    roots[0] = q / qa;
    roots[1] = abs(q) > 1e-30 ? qc / q : 2.0;
  }
  float best = 2.0;
  for (int i = 0; i < 2; ++i) {
    const float s = roots[i];
    if (s > after && s <= 1.0 && (a.y + s * e.y) * yB >= 0.0) best = min(best, s);  // the cone's own nappe
  }
  return best;
}

// Row j of an H-row equirect spans y in [rowBottom(j), rowTop(j)].
float rowTop(int j, int rows) { return cos(kPi * float(j) / float(rows)); }
float rowBottom(int j, int rows) { return cos(kPi * float(j + 1) / float(rows)); }

// The column and row of direction p, from the first guess of atan/acos corrected by the
// same boundary tests the crossings use (a device's atan and acos may be a few ulps off
// its sin and cos, and a piece given the wrong pixel would take the wrong radiance).
int pixelColumn(vec3 p, int columns) {
  int column = clamp(int(floor((longitudeOf(p) / kTwoPi + 0.5) * float(columns))), 0, columns - 1);
  for (int i = 0; i < 2; ++i) {
    if (column > 0 && dot(meridianNormal(columnLongitude(column, columns)), p) < 0.0) --column;
    if (column < columns - 1 && dot(meridianNormal(columnLongitude(column + 1, columns)), p) > 0.0) ++column;
  }
  return column;
}

int pixelRow(float y, int rows) {
  int row = clamp(int(floor(acos(y) / kPi * float(rows))), 0, rows - 1);
  for (int i = 0; i < 2; ++i) {
    if (row > 0 && y > rowTop(row, rows)) --row;
    if (row < rows - 1 && y < rowBottom(row, rows)) ++row;
  }
  return row;
}

// Whether direction p lies in pixel (column, row), by the boundary tests pixelColumn and
// pixelRow correct with.
bool inPixel(vec3 p, int column, int row, int columns, int rows) {
  const float y = p.y / length(p);
  return (column == 0 || dot(meridianNormal(columnLongitude(column, columns)), p) >= 0.0) &&
         (column == columns - 1 || dot(meridianNormal(columnLongitude(column + 1, columns)), p) <= 0.0) &&
         (row == 0 || y <= rowTop(row, rows)) && (row == rows - 1 || y >= rowBottom(row, rows));
}

// The integral of L from yRef (in row rowRef) up to y = rowBottom(row) in `column`.
vec3 columnIntegral(sampler2D source, int column, int row, float yRef, int rowRef, int rows) {
  if (row == rowRef) return texelFetch(source, ivec2(column, row), 0).rgb * (rowBottom(row, rows) - yRef);
  if (row < rowRef) {  // above the reference: rows row+1 .. rowRef-1 whole, and rowRef above yRef
    vec3 sum = texelFetch(source, ivec2(column, rowRef), 0).rgb * (rowTop(rowRef, rows) - yRef);
    for (int j = row + 1; j < rowRef; ++j)
      sum += texelFetch(source, ivec2(column, j), 0).rgb * (rowTop(j, rows) - rowBottom(j, rows));
    return sum;
  }
  vec3 sum = texelFetch(source, ivec2(column, rowRef), 0).rgb * (yRef - rowBottom(rowRef, rows));
  for (int j = rowRef + 1; j <= row; ++j)
    sum += texelFetch(source, ivec2(column, j), 0).rgb * (rowTop(j, rows) - rowBottom(j, rows));
  return -sum;
}

// One edge's share of -loop integral of (G - G(yRef)) d psi, from corner a to corner b:
// rgb for the source, w for L = 1 (the texel's solid angle, from the same arithmetic).
vec4 edgeIntegral(sampler2D source, vec3 a, vec3 b, float yRef, int rowRef) {
  const ivec2 texels = textureSize(source, 0);
  const int columns = texels.x, rows = texels.y;
  const vec3 e = b - a;
  vec4 sum = vec4(0.0);
  float s = 0.0;
  for (int piece = 0; piece < 16384 && s < 1.0; ++piece) {
    // The pixel this piece runs through: where the edge is just past s.
    const vec3 p = a + min(s + 1e-5, 0.5 * (s + 1.0)) * e;
    const float y = clamp(p.y / length(p), -1.0, 1.0);
    const int column = pixelColumn(p, columns);
    const int row = pixelRow(y, rows);
    float next = 1.0;
    next = min(next, meridianCrossing(a, e, columnLongitude(column, columns), s));
    next = min(next, meridianCrossing(a, e, columnLongitude(column + 1, columns), s));
    if (row > 0) next = min(next, coneCrossing(a, e, rowTop(row, rows), s));
    if (row < rows - 1) next = min(next, coneCrossing(a, e, rowBottom(row, rows), s));
    // In float a near-tangent crossing can be missed: if the piece leaves its pixel before
    // `next`, bisect for where it does. (Not for an edge that runs along a pixel boundary,
    // as the meridians through a pole do: there membership is rounding.)
    const float inside = min(s + 1e-5, 0.5 * (s + next));
    if (inPixel(a + inside * e, column, row, columns, rows) &&
        (!inPixel(a + mix(inside, next, 0.5) * e, column, row, columns, rows) ||
         !inPixel(a + mix(inside, next, 0.999) * e, column, row, columns, rows))) {
      float lo = inside, hi = next;
      for (int i = 0; i < 24; ++i) {
        const float mid = 0.5 * (lo + hi);
        if (inPixel(a + mid * e, column, row, columns, rows)) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      next = hi;
    }
    // d psi, and (y - yBottom) d psi and (y - yRef) d psi, integrated over the piece by
    // 3-point Gauss in s: on a piece (inside one pixel) y and d psi / ds are smooth.
    // Only arithmetic: a device's atan may be a few ulps off, too much for the small
    // differences a piece makes.
    const float yBottom = rowBottom(row, rows);
    float dPsi = 0.0, aboveBottom = 0.0, aboveRef = 0.0;
    for (int g = 0; g < 3; ++g) {
      const vec3 q = a + mix(s, next, kGaussNodes[g]) * e;
      const float across = dot(q.xz, q.xz);
      if (across <= 0.0) continue;  // the pole: d psi / ds is 0 on the meridians through it
      const float psiRate = kGaussWeights[g] * (q.x * e.z - q.z * e.x) / across;  // psi = atan(x, -z)
      const float y = q.y / length(q);
      dPsi += psiRate;
      aboveBottom += psiRate * (y - yBottom);
      aboveRef += psiRate * (y - yRef);
    }
    const float span = next - s;
    dPsi *= span;
    aboveBottom *= span;
    aboveRef *= span;
    // On this piece G - G(yRef) = D + L (y - yBottom).
    const vec3 radiance = texelFetch(source, ivec2(column, row), 0).rgb;
    const vec3 below = columnIntegral(source, column, row, yRef, rowRef, rows);
    sum.rgb -= below * dPsi + radiance * aboveBottom;
    sum.w -= aboveRef;
    s = next;
  }
  return sum;
}

// The average radiance over cube texel `texel` of `face` (size x size).
vec3 equirectTexelAverage(sampler2D source, uint face, uvec2 texel, uint size) {
  const vec2 lo = vec2(texel) / float(size), hi = vec2(texel + 1u) / float(size);
  const vec3 corners[4] = {cubeDirection(face, lo), cubeDirection(face, vec2(hi.x, lo.y)),
                           cubeDirection(face, hi), cubeDirection(face, vec2(lo.x, hi.y))};
  // At a pole (the +Y or -Y face's centre on or inside the texel) measure G from the pole.
  const bool pole = (face == 2u || face == 3u) && all(lessThanEqual(lo, vec2(0.5))) &&
                    all(greaterThanEqual(hi, vec2(0.5)));
  const int rows = textureSize(source, 0).y;
  const float yRef = pole ? (face == 2u ? 1.0 : -1.0) : cubeDirection(face, 0.5 * (lo + hi)).y;
  const int rowRef = pixelRow(yRef, rows);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 4; ++i) sum += edgeIntegral(source, corners[i], corners[(i + 1) % 4], yRef, rowRef);
  return sum.rgb / sum.w;
}

#endif
