# Geometric tortuosity by the Path Tracking Method on a regular grid (Sobieski & Lipiński 2019,
# sections 2.2.3 and 3.5): one path from each of 50 × 50 start points on the bottom plane of a
# bed up to its top plane, tau = L_p / L_0 for each. The bed is a simple cubic packing of
# 6 × 6 × 10 spheres of radius 1 mm on a 2 mm lattice whose centres are displaced by 50 µm
# sines (so that no four are coplanar), or the bed of a CSV file (`x,y,z,r` [m], as
# generate_bed.jl writes). Prints the summary as `key = value unit` in SI units, a corner of the
# tau map, tau_mean under each named rule set, and writes the map as CSV and as an SVG heat map
# and the paths as legacy VTK for ParaView (OUT.csv, OUT.svg, OUT.vtk).
#
# Run:  POREBED_LIBRARY=/path/to/libporebed.so julia examples/julia/tortuosity.jl [OUT [bed.csv]]
# OUT defaults to "tortuosity" in the current folder. The binding is taken from
# POREBED_JULIA_PATH (PoreBed.jl itself, its src/ folder or the package folder, e.g.
# <prefix>/share/porebed/julia) or else from this source tree.
#
# Every failed check prints "check FAIL: ..." and exits with status 1.
using Printf

function porebed_source()
    path = get(ENV, "POREBED_JULIA_PATH", "")
    isempty(path) && return normpath(joinpath(@__DIR__, "..", "..", "bindings", "julia", "src", "PoreBed.jl"))
    for candidate in (path, joinpath(path, "PoreBed.jl"), joinpath(path, "src", "PoreBed.jl"))
        isfile(candidate) && return candidate
    end
    error("POREBED_JULIA_PATH = $path is neither PoreBed.jl nor a folder holding PoreBed.jl or src/PoreBed.jl")
end

include(porebed_source())
using .PoreBed

function fail(message)
    println("check FAIL: ", message)
    exit(1)
end

# 6 × 6 × 10 spheres of radius 1 mm, centres on a 2 mm lattice displaced by 50 µm sines of the
# running number i (k outer, m inner), in a 12 × 12 × 20 mm box.
function jittered_simple_cubic()
    c = Matrix{Float64}(undef, 3, 360)
    i = 0
    for k in 0:9, j in 0:5, m in 0:5
        i += 1
        c[:, i] = [2e-3 * m + 1e-3 + 5e-5 * sin(1.3 * i),
                   2e-3 * j + 1e-3 + 5e-5 * sin(2.1 * i),
                   2e-3 * k + 1e-3 + 5e-5 * sin(0.7 * i)]
    end
    return bed_from_arrays(c, fill(1e-3, 360), (12e-3, 12e-3, 20e-3))
end

function main(args)
    out = length(args) >= 1 ? args[1] : "tortuosity"
    bed = length(args) >= 2 ? read_bed_csv(args[2]) : jittered_simple_cubic()
    nx, ny = 50, 50
    println("porebed ", PoreBed.version_string(), ": Path Tracking Method, rule set S0, ", nx, " × ", ny,
            " start points, paths along z, bed of ", nspheres(bed), " spheres")

    # Report each quarter of the way; returning false (or nothing) goes on, true would cancel.
    next_quarter = Ref(0)
    function progress(fraction, stage)
        if fraction * 4 >= next_quarter[]
            @printf("# progress %3d %% (%s)\n", round(Int, 100 * fraction), stage)
            next_quarter[] = floor(Int, fraction * 4) + 1
        end
        return false
    end
    result = tortuosity(bed; nx = nx, ny = ny, polylines = true, progress = progress)

    s = result.summary
    println("summary:")
    for (i, key) in enumerate(keys(s))
        @printf("  %-20s = %.10g %s\n", String(key), s[i], ptm_summary_unit(i))
    end

    # tau_map[i, j]: i along x, j along y (1-based); NaN where a path failed.
    println("tau map, start points (1..4, 1..4) (i along x, j along y):")
    for j in 1:4
        println("  ", join((@sprintf("%.4f", result.tau_map[i, j]) for i in 1:4), "  "))
    end
    p = paths(result)
    line = polyline(result, 1, 1)
    @printf("path of start point (1, 1): %d points, %d steps, L_p = %.6g m, tau = %.6g\n",
            size(line, 2), p.steps[1], p.length[1], p.tau[1])

    println("tau_mean by rule set:")
    for v in ptm_variants()
        r = tortuosity(bed; nx = nx, ny = ny, variant = v)
        @printf("  %-3s tau_mean = %.6f (%d of %d paths ok)\n", v, r.summary.tau_mean,
                Int(r.summary.paths_ok), Int(r.summary.paths))
        close(r)
    end

    write_map_csv(result, out * ".csv")
    write_heatmap_svg(result, out * ".svg")
    write_paths_vtk(result, out * ".vtk")
    println("wrote ", out, ".csv, ", out, ".svg and ", out, ".vtk")

    finite = filter(isfinite, vec(result.tau_map))
    s.paths == nx * ny || fail("$(s.paths) start points, not $(nx * ny)")
    length(finite) == s.paths_ok || fail("the map has $(length(finite)) finite entries, the summary $(s.paths_ok) ok paths")
    isempty(finite) || abs(s.tau_mean - sum(finite) / length(finite)) <= 1e-12 ||
        fail("tau_mean $(s.tau_mean) is not the mean of the map")
    isempty(finite) || s.tau_min >= 1 || fail("tau_min = $(s.tau_min) is below 1")
    if length(args) < 2 && s.paths_ok != s.paths
        fail("$(Int(s.paths_failed)) paths failed in the jittered simple cubic bed")
    end
    close(result)
    close(bed)
end

main(ARGS)
