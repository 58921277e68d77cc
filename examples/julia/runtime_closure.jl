# Closures at run time from a Phi model: the paper's published functions of sigma (the built-in
# model "paper-A": Eqs. 11-20 of Sobieski & Lipiński 2019, set A) evaluated for one packed-bed zone
# and for many cells at once, as a CFD solver would, at any mean diameter (beds packed by the
# Radius Expansion Method are geometrically similar, so the model serves every d_mean); the range
# policy (refused, or extrapolated on request); then a model of one's own - the paper's Eqs. 11, 19
# and 20 as printed functions plus a pore-network permeability K(sigma) with its covariance -
# written as JSON (OUT.json), read back and used with a network-calibrated law (A = 1/K). SI units
# throughout.
#
# Run:  POREBED_LIBRARY=/path/to/libporebed.so julia examples/julia/runtime_closure.jl [OUT]
# OUT defaults to "runtime_model" in the current folder. The binding is taken from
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

close_to(x, y, rtol) = abs(x - y) <= rtol * abs(y)

# The paper's Eqs. 11, 19 and 20 (set A, sigma in mm).
eq11(s) = 0.4124 - 0.0005 * s - 0.0013 * s^2
eq19(s) = 1001 - 9.6 * exp(2 * s)
eq20(s) = 1.208 + 0.006 * exp(1.54 * s)

function main(args)
    out = length(args) >= 1 ? args[1] : "runtime_model"
    a = builtin_phi_model("paper-A")
    d_mean = phi_setup(a).d_mean          # the paper's d_e = 6.072 mm
    sigma = 0.6e-3
    i = info(a)
    println("porebed ", PoreBed.version_string(), ": ", sprint(show, a))
    @printf("fitted on sigma/d_mean in [%.4g, %.4g]: sigma = %.4g .. %.4g mm at d_mean = %.4g mm\n",
            i.x_min, i.x_max, i.x_min * d_mean * 1e3, i.x_max * d_mean * 1e3, d_mean * 1e3)

    # Every quantity the model holds, at the paper's bed.
    e = phi_eval(a, d_mean, sigma)
    println("Phi(sigma) at d_mean = 6.072 mm, sigma = 0.6 mm:")
    for (k, key) in enumerate(PHI_QUANTITY_KEYS)
        (e.flags[k] & PB_PHI_VALUE_ABSENT) == 0 || continue
        @printf("  %-18s = %.10g %s\n", String(key), e.values[k], phi_quantity_unit(k))
    end

    # One zone: Ergun, and the paper's Kozeny-Carman form with the tau of Eq. 20; water at 0.01 m/s.
    for (title, law) in (("Ergun", PB_LAW_ERGUN), ("Kozeny-Carman (paper, tau of Eq. 20)", PB_LAW_KOZENY_CARMAN_PAPER))
        c = closure(a, law, d_mean, sigma; mu = 1e-3, rho = 998.2, velocity = 0.01)
        println(title, ":")
        for (k, key) in enumerate(CLOSURE_KEYS)
            @printf("  %-18s = %.10g %s\n", String(key), c[k], closure_value_unit(k))
        end
    end
    ergun = closure(a, PB_LAW_ERGUN, d_mean, sigma)
    println("\nconstant/porosityProperties:")
    print(openfoam_entry(ergun.A, ergun.B; zone_name = "packedBed", cell_zone = "bedZone"))

    # Many cells, each with its own distribution: d_mean 3 .. 8 mm, sigma/d_mean 0.02 .. 0.18.
    n = 12
    dm = [3e-3 + 5e-3 * (k - 1) / (n - 1) for k in 1:n]
    sd = [dm[k] * (0.02 + 0.16 * (k - 1) / (n - 1)) for k in 1:n]
    cells = closure_cells(a, PB_LAW_ERGUN, dm, sd)
    println("\ncells (Ergun): d_mean [mm]  sigma [mm]  porosity  d [1/m^2]  f [1/m]")
    for k in 1:n
        @printf("  %6.3f  %6.4f  %.6f  %.6e  %.6e\n", dm[k] * 1e3, sd[k] * 1e3, cells.porosity[k],
                cells.d[k], cells.f[k])
    end

    # The range policy: outside the fitted sigma/d_mean refused, or computed and flagged on request.
    refused = try
        closure(a, PB_LAW_ERGUN, d_mean, 1.5e-3)
        nothing
    catch err
        err
    end
    refused isa PoreBedError && refused.status == PB_ERR_OUT_OF_RANGE ||
        fail("sigma = 1.5 mm, outside the fitted range, was not refused: $(repr(refused))")
    println("\nsigma = 1.5 mm: ", refused.name)
    x = closure(a, PB_LAW_ERGUN, d_mean, 1.5e-3; extrapolate = true)
    @printf("sigma = 1.5 mm, extrapolated: porosity = %.6f, d = %.6e 1/m^2 (extrapolated = %s)\n",
            x.porosity, x.d, x.extrapolated)

    # A model of one's own, written as JSON and read back; K gives the network-calibrated laws.
    m = PhiModel(d_mean)
    paper_range = (x_unit = 1e-3, x_min = 0.0001, x_max = 1.15)     # sigma in mm, the paper's range
    add_function!(m, :porosity, PB_MODEL_M2, [0.4124, -0.0005, -0.0013]; paper_range...)
    add_function!(m, :S0_carman, PB_MODEL_M4, [1001, -9.6, 2]; paper_range...)
    add_function!(m, :tau, PB_MODEL_M4, [1.208, 0.006, 1.54]; paper_range...)
    add_function!(m, :K, PB_MODEL_M1, [4.4e-8, 1e-9]; covariance = [4e-20 -1e-21; -1e-21 1e-20],
                  n_points = 25, paper_range...)
    set_text!(m, :name, "example")
    set_text!(m, :description, "the paper's Eqs. 11, 19 and 20 and a made-up K(sigma) = 4.4e-8 + 1e-9 sigma/mm m^2")
    set_setup!(m, :porosity, 0.413)
    path = write_json(m, out * ".json")
    r = load_phi_model(path)
    println("\nwrote and read ", path, ": ", sprint(show, r))
    own = phi_eval(r, d_mean, sigma)
    @printf("K = %.6e +- %.2e m^2 at sigma = 0.6 mm\n", own.values.K, own.sd.K)
    network = closure(r, PB_LAW_NETWORK_ERGUN, d_mean, sigma)
    @printf("network Ergun: A = 1/K = %.6e 1/m^2, B = %.6e 1/m (Ergun's A = %.6e 1/m^2)\n",
            network.A, network.B, ergun.A)

    # Checks.
    close_to(e.values.porosity, eq11(0.6), 1e-12) || fail("porosity is not Eq. 11")
    close_to(e.values.S0_carman, eq19(0.6), 1e-12) || fail("S0_carman is not Eq. 19")
    close_to(e.values.tau, eq20(0.6), 1e-12) || fail("tau is not Eq. 20")
    close_to(ergun.d32, 6 / eq19(0.6), 1e-12) || fail("d32 is not 6/S0_carman")
    for k in 1:n
        c = closure(a, PB_LAW_ERGUN, dm[k], sd[k])
        cells.d[k] == c.d && cells.f[k] == c.f && cells.porosity[k] == c.porosity ||
            fail("cell $k differs from its single-cell closure")
    end
    close_to(closure(a, PB_LAW_ERGUN, 2 * d_mean, 2 * sigma).porosity, ergun.porosity, 1e-12) ||
        fail("the porosity is not a function of sigma/d_mean alone")
    x.extrapolated && close_to(x.porosity, eq11(1.5), 1e-12) || fail("the extrapolated porosity is not Eq. 11")
    close_to(closure(r, PB_LAW_ERGUN, d_mean, sigma).A, ergun.A, 1e-12) ||
        fail("the model read back does not give paper-A's Ergun closure")
    close_to(own.values.K, 4.4e-8 + 0.6e-9, 1e-12) && own.sd.K > 0 || fail("K or its uncertainty is wrong")
    close_to(network.A, 1 / own.values.K, 1e-14) && close_to(network.B, ergun.B, 1e-12) ||
        fail("the network law is not A = 1/K with Ergun's B")
    foreach(close, (a, m, r))
end

main(ARGS)
