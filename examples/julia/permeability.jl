# Permeability of a packed bed from its pore network, and the shortest-path tortuosity
# (docs/method.md#pore-network). The bed is a simple cubic packing of 6 × 6 × 8 spheres of radius 1 mm
# on a 2 mm lattice whose centres are displaced by 0.2 µm sines (so that no four are coplanar),
# in the box tangent to it, or the bed of a CSV file (`x,y,z,r` [m], as generate_bed.jl writes).
# Prints the summary as `key = value unit` in SI units (K, K / K_Ergun, the shortest-path tau, ...),
# a corner of the 20 × 20 tau map and the inlet flux recomputed from the throats, and writes the
# network as legacy VTK for ParaView (OUT.vtk).
#
# Run:  POREBED_LIBRARY=/path/to/libporebed.so julia examples/julia/permeability.jl [OUT [bed.csv]]
# OUT defaults to "network" in the current folder. The binding is taken from POREBED_JULIA_PATH
# (PoreBed.jl itself, its src/ folder or the package folder, e.g. <prefix>/share/porebed/julia)
# or else from this source tree.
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

# 6 × 6 × 8 spheres of radius 1 mm, centres on a 2 mm lattice displaced by 0.2 µm sines of the
# running number i (k outer, m inner), in the 12 × 12 × 16 mm box tangent to the lattice.
function jittered_simple_cubic()
    c = Matrix{Float64}(undef, 3, 288)
    i = 0
    for k in 0:7, j in 0:5, m in 0:5
        i += 1
        c[:, i] = [2e-3 * m + 1e-3 + 2e-7 * sin(1.3 * i),
                   2e-3 * j + 1e-3 + 2e-7 * sin(2.1 * i),
                   2e-3 * k + 1e-3 + 2e-7 * sin(0.7 * i)]
    end
    return bed_from_arrays(c, fill(1e-3, 288), (12e-3, 12e-3, 16e-3))
end

function main(args)
    out = length(args) >= 1 ? args[1] : "network"
    bed = length(args) >= 2 ? read_bed_csv(args[2]) : jittered_simple_cubic()
    println("porebed ", PoreBed.version_string(), ": pore-network permeability along z, bed of ",
            nspheres(bed), " spheres")
    r = permeability(bed; axis = :z, options = (tau_nx = 20, tau_ny = 20),
                     progress = (fraction, stage) -> (@printf("# %-14s %3d %%\n", stage, round(Int, 100 * fraction)); false))
    s = r.summary
    println("summary:")
    for (i, key) in enumerate(keys(s))
        @printf("  %-22s = %.10g %s\n", String(key), s[i], pore_summary_unit(i))
    end
    println("shortest-path tau map, start cells (1..4, 1..2):")
    for j in 1:2
        println("  ", join((@sprintf("%.5f", r.tau_map[i, j]) for i in 1:4), "  "))
    end

    # K = Q μ L / (A Δp) with μ = 1, Δp = 1: Q is the flux leaving the inlet pores.
    p, t = pores(r), throats(r)
    inlet = p.boundary .== 1
    q = sum(t.flux[k] * (inlet[t.pores[1, k]] - inlet[t.pores[2, k]]) for k in 1:r.nthroats)
    @printf("Q L / A = %.6g m2 (K = %.6g m2), %d inlet pores\n", q * s.length / s.area, s.K, count(inlet))
    write_vtk(r, out * ".vtk")
    println("wrote ", out, ".vtk")

    s.K > 0 && isfinite(s.K) || fail("K = $(s.K) is not positive and finite")
    abs(s.K_over_ergun - s.K / s.K_ergun) <= 1e-14 * s.K_over_ergun || fail("K_over_ergun is not K / K_ergun")
    abs(q * s.length / s.area - s.K) <= 1e-6 * s.K || fail("the inlet flux does not give K")
    size(r.tau_map) == (20, 20) && all(>=(1), r.tau_map) || fail("the tau map is not 20 × 20 of tau >= 1")
    length(p.pressure) == s.pores && size(t.pores, 2) == s.throats || fail("records and summary disagree")
    close(r)
    close(bed)
end

main(ARGS)
