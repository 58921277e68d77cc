/* Geometric tortuosity of a bed by the Path Tracking Method, from C.
 *   porebed_example_c_tortuosity [BED.csv]
 * Without a file it uses a jittered simple-cubic lattice of 6 x 6 x 10 spheres (radius 1 mm).
 * Prints the summary and writes the tau map as CSV and an SVG heat map. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "porebed/porebed.h"

static int fail(const char* what) {
  fprintf(stderr, "%s: %s\n", what, pb_last_error());
  return 1;
}

static pb_bed* lattice(void) {
  double centers[3 * 360], radii[360];
  int i = 0;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 6; ++j)
      for (int m = 0; m < 6; ++m, ++i) {
        centers[3 * i] = 2e-3 * m + 1e-3 + 5e-5 * sin(1.3 * (i + 1));
        centers[3 * i + 1] = 2e-3 * j + 1e-3 + 5e-5 * sin(2.1 * (i + 1));
        centers[3 * i + 2] = 2e-3 * k + 1e-3 + 5e-5 * sin(0.7 * (i + 1));
        radii[i] = 1e-3;
      }
  pb_bed* bed = NULL;
  return pb_bed_create_from_arrays(360, centers, radii, 0.012, 0.012, 0.02, 0, &bed) == PB_OK ? bed : NULL;
}

int main(int argc, char** argv) {
  pb_bed* bed = NULL;
  if (argc > 1 ? pb_bed_read_csv(argv[1], &bed) != PB_OK : (bed = lattice()) == NULL) return fail("bed");
  pb_ptm_options* options = NULL;
  if (pb_ptm_options_create(&options) != PB_OK || pb_ptm_options_set_variant(options, "S0") != PB_OK)
    return fail("options");
  enum { NX = 20, NY = 20 };
  double* map = malloc(sizeof(double) * NX * NY);
  double summary[PB_PTM_SUMMARY_COUNT];
  pb_ptm_result* result = NULL;
  if (map == NULL) return 1;
  if (pb_tortuosity_grid(bed, NX, NY, options, NULL, NULL, NX * NY, map, PB_PTM_SUMMARY_COUNT, summary, &result) !=
      PB_OK)
    return fail("pb_tortuosity_grid");
  for (int32_t v = 0; v < PB_PTM_SUMMARY_COUNT; ++v)
    printf("%-20s %.10g %s\n", pb_ptm_summary_key(v), summary[v], pb_ptm_summary_unit(v));
  printf("tau at start point (0, 0) = %.6f, at (%d, %d) = %.6f\n", map[0], NX - 1, NY - 1, map[NX * NY - 1]);
  if (pb_ptm_result_write_map_csv(result, "tau_map.csv") != PB_OK ||
      pb_ptm_result_write_heatmap_svg(result, "tau_map.svg") != PB_OK)
    return fail("writing the map");
  printf("written tau_map.csv and tau_map.svg\n");
  pb_ptm_result_destroy(result);
  pb_ptm_options_destroy(options);
  pb_bed_destroy(bed);
  free(map);
  return 0;
}
