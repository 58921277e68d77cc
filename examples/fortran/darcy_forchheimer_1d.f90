!> A 1D Darcy-Forchheimer solver that takes its packed-bed closure from porebed at run time:
!> for a uniform bed, and for segregated beds whose sigma varies along the column.
!>
!> A column of N cells over L = 1 m carries water at an imposed superficial velocity U (the flow
!> is incompressible and one-dimensional, so U is the same in every cell). The middle third of
!> the column is a packed bed; the rest is free fluid. In every case the program integrates the
!> steady momentum balance dp/dx = S cell by cell from the outlet (p = 0 there, as a fixed-value
!> outlet), with S = 0 in free fluid and, in the bed, the source term of OpenFOAM's
!> DarcyForchheimer model with the OpenFOAM d and f porebed returns:
!>     S = -(mu d + rho |U| f/2) U.
!>
!> 1. A uniform bed of the paper's Gaussian distribution (d_e = 6.072 mm, sigma = 0.6 mm,
!>    porosity 0.413): `pb_closure_runtime()` gives its Ergun closure (no handle, no files), and
!>    the total pressure drop must equal the analytic (A mu U + B rho U^2) L_porous (paper
!>    Eq. 1).
!> 2. Segregated beds of spheres of d_mean = 6.072 mm whose width sigma varies along the bed,
!>    with the closure of a Phi model: the functions porosity(sigma), S0(sigma), ... a study
!>    fitted (docs/runtime.md). The model is read once - the model.json given as the first
!>    command-line argument, else the paper's built-in functions "paper-A" (Eqs. 11-20) - and
!>    one `pb_phi_model_closure_cells()` call gives the Ergun d, f and porosity of every bed
!>    cell from its own (d_mean, sigma), as a solver would after each change of the
!>    distribution field.
!>    (a) A layered bed of 5 layers of equal thickness, sigma = 0.1, 0.35, 0.6, 0.85, 1.1 mm:
!>        the total pressure drop must equal the analytic sum over the layers of
!>        (A_i mu U + B_i rho U^2) L_i, with A_i and B_i from `pb_phi_model_closure()` at each
!>        layer's sigma, to 1e-10 relative.
!>    (b) A graded bed, sigma rising linearly from 0.1 mm at the bed's inlet to 1.1 mm at its
!>        outlet: the closure at the cell centres makes the finite-volume pressure drop the
!>        midpoint rule of the integral of (A(sigma(x)) mu U + B(sigma(x)) rho U^2) over the
!>        bed. It is compared with that integral computed independently by composite
!>        Gauss-Legendre quadrature with `pb_phi_model_closure()` at the quadrature points: the
!>        difference must stay within the midpoint rule's error bound L h^2 max|g''| / 24 and
!>        fall as h^2 - halving dx divides it by 4 (the ratio is checked within [3.5, 4.5]).
!>
!> Every check prints "check OK" or "check FAIL"; a failed check or a failed porebed call prints
!> the reason and ends with `stop 1`.
!>
!> Usage: porebed_example_fortran_darcy_forchheimer [model.json]
program porebed_example_darcy_forchheimer_1d
  use, intrinsic :: iso_c_binding, only: c_double, c_int32_t
  use, intrinsic :: iso_fortran_env, only: error_unit
  use, intrinsic :: ieee_arithmetic, only: ieee_is_nan
  use porebed
  implicit none

  ! Bed: the paper's Gaussian distribution at its porosity.
  real(c_double), parameter :: d_mean = 6.072e-3_c_double    ! [m] mean particle diameter d_e
  real(c_double), parameter :: sigma = 0.6e-3_c_double       ! [m] standard deviation
  real(c_double), parameter :: porosity = 0.413_c_double     ! [1]
  ! Fluid: water.
  real(c_double), parameter :: mu = 1e-3_c_double            ! [Pa s]
  real(c_double), parameter :: rho = 998.2_c_double          ! [kg/m^3]
  real(c_double), parameter :: velocity = 0.01_c_double      ! [m/s] superficial velocity U
  ! Column: N cells (a multiple of 3, so that the middle third is a whole number of cells).
  real(c_double), parameter :: length = 1.0_c_double         ! [m]
  integer, parameter :: n_cells = 300
  real(c_double), parameter :: tolerance = 1e-10_c_double    ! relative
  ! Segregated beds: the layers' sigma [m], and the graded bed's sigma at its inlet and outlet.
  integer, parameter :: n_layers = 5
  real(c_double), parameter :: layer_sigma(n_layers) = [0.1e-3_c_double, 0.35e-3_c_double, &
                                                        0.6e-3_c_double, 0.85e-3_c_double, &
                                                        1.1e-3_c_double]
  real(c_double), parameter :: sigma_in = 0.1e-3_c_double, sigma_out = 1.1e-3_c_double
  ! The graded bed's resolutions: N, 2N and 4N cells.
  integer, parameter :: n_levels = 3

  real(c_double) :: closure(PB_CLOSURE_COUNT), dx, d, f, A, B, d32, ergun_A, ergun_B
  real(c_double) :: p(0:n_cells)   ! [Pa] pressure at the cell faces, p(0) inlet, p(n) outlet
  real(c_double) :: source(n_cells), l_porous, dp_numeric, dp_analytic, dp_library
  logical :: porous(n_cells)
  integer :: i, n_porous, n_failed
  integer(c_int32_t) :: ierr
  ! Faces where the pressure is printed: inlet, in front of the bed, bed inlet, middle, bed
  ! outlet, behind the bed, outlet.
  integer, parameter :: probes(7) = [0, n_cells / 4, n_cells / 3, n_cells / 2, &
                                     2 * n_cells / 3, 3 * n_cells / 4, n_cells]

  write(*, '(a)') 'porebed ' // pb_version_string() // ': 1D Darcy-Forchheimer column (Fortran)'
  n_failed = 0

  ! ======================================================================================
  ! 1. uniform bed: pb_closure_runtime
  ! ======================================================================================

  ! --- the closure, at run time
  call pb_closure_runtime(PB_LAW_ERGUN, d_mean, sigma, porosity, 0.0_c_double, mu, rho, &
                          velocity, closure, ierr)
  if (ierr /= PB_OK) call fail_call('pb_closure_runtime')
  d = closure(PB_CLOSURE_D)     ! OpenFOAM DarcyForchheimer d [1/m^2]
  f = closure(PB_CLOSURE_F)     ! OpenFOAM DarcyForchheimer f [1/m]
  A = closure(PB_CLOSURE_A)     ! Darcy coefficient of -dp/dx = A mu v + B rho v^2 [1/m^2]
  B = closure(PB_CLOSURE_B)     ! Forchheimer coefficient [1/m]
  d32 = closure(PB_CLOSURE_D32)
  write(*, '(a)') '# Ergun closure of the bed (pb_closure_runtime):'
  do i = 1, pb_closure_value_count()
    write(*, '(a, a, es23.15e3, 1x, a)') '#   ', pb_closure_value_key(int(i, c_int32_t)) // &
      repeat(' ', max(0, 18 - len(pb_closure_value_key(int(i, c_int32_t))))) // '= ', closure(i), &
      pb_closure_value_unit(int(i, c_int32_t))
  end do

  ! --- the mesh: porous cells in the middle third
  dx = length / n_cells
  porous = .false.
  porous(n_cells / 3 + 1:2 * n_cells / 3) = .true.
  n_porous = count(porous)
  l_porous = n_porous * dx

  ! --- momentum source per cell, OpenFOAM's DarcyForchheimer form
  where (porous)
    source = -(mu * d + rho * abs(velocity) * f / 2) * velocity
  elsewhere
    source = 0
  end where

  ! --- integrate dp/dx = S from the outlet (p = 0) to the inlet, face by face
  call integrate_from_outlet(source, dx, p)

  write(*, '(a, i0, a, i0, a, f8.6, a, f8.6, a, f5.3, a)') '# ', n_cells, ' cells, ', &
    n_porous, ' porous cells (', n_cells / 3 * dx, ' m to ', 2 * n_cells / 3 * dx, &
    ' m), U = ', velocity, ' m/s, water'
  write(*, '(a)') '#        x [m]          p [Pa]'
  do i = 1, size(probes)
    write(*, '(f14.6, es18.9e3)') probes(i) * dx, p(probes(i))
  end do

  ! --- checks
  dp_numeric = p(0) - p(n_cells)
  dp_analytic = (A * mu * velocity + B * rho * velocity**2) * l_porous
  dp_library = closure(PB_CLOSURE_PRESSURE_GRAD) * l_porous
  ! Ergun at the bed's Sauter diameter, recomputed here.
  ergun_A = 150 * (1 - porosity)**2 / (porosity**3 * d32**2)
  ergun_B = 1.75_c_double * (1 - porosity) / (porosity**3 * d32)

  write(*, '(a, es23.15e3, a)') 'pressure drop, numerical      ', dp_numeric, ' Pa'
  write(*, '(a, es23.15e3, a)') 'pressure drop, analytic       ', dp_analytic, &
    ' Pa   (A mu U + B rho U^2) L_porous'
  write(*, '(a, es23.15e3)') 'relative difference          ', relative(dp_numeric, dp_analytic)
  call check('numerical pressure drop = (A mu U + B rho U^2) L_porous', dp_numeric, dp_analytic)
  call check('analytic pressure drop = pb closure -dp/dx * L_porous', dp_analytic, dp_library)
  call check('d = A (OpenFOAM DarcyForchheimer)', d, A)
  call check('f = 2 B (OpenFOAM DarcyForchheimer)', f, 2 * B)
  call check('A = 150 (1-phi)^2/(phi^3 d32^2) (Ergun)', A, ergun_A)
  call check('B = 1.75 (1-phi)/(phi^3 d32) (Ergun)', B, ergun_B)
  call check('free fluid: no pressure change before the bed', p(0), p(n_cells / 3))
  call check('free fluid: no pressure change after the bed', p(2 * n_cells / 3), p(n_cells))
  if (n_failed == 0) &
    write(*, '(a)') 'pressure drop matches the analytic Darcy-Forchheimer value: OK'

  ! ======================================================================================
  ! 2. segregated beds: a Phi model, read once, asked for every bed cell
  ! ======================================================================================
  call segregated_beds()

  if (n_failed > 0) then
    write(error_unit, '(i0, a)') n_failed, ' check(s) failed'
    stop 1
  end if
  write(*, '(a)') 'all checks passed'

contains

  real(c_double) function relative(a_value, b_value)
    real(c_double), intent(in) :: a_value, b_value
    relative = abs(a_value - b_value) / max(abs(b_value), tiny(b_value))
  end function relative

  !> Count and report a value that differs from its reference by more than `tolerance`.
  subroutine check(what, value, reference)
    character(len=*), intent(in) :: what
    real(c_double), intent(in) :: value, reference
    if (relative(value, reference) <= tolerance) then
      write(*, '(a)') 'check OK:   ' // what
    else
      n_failed = n_failed + 1
      write(*, '(a, es23.15e3, a, es23.15e3)') 'check FAIL: ' // what // ': ', value, ' vs ', &
        reference
    end if
  end subroutine check

  !> Count and report a condition that does not hold.
  subroutine check_that(what, ok)
    character(len=*), intent(in) :: what
    logical, intent(in) :: ok
    if (ok) then
      write(*, '(a)') 'check OK:   ' // what
    else
      n_failed = n_failed + 1
      write(*, '(a)') 'check FAIL: ' // what
    end if
  end subroutine check_that

  !> A porebed call failed: say which and why, and stop.
  subroutine fail_call(what)
    character(len=*), intent(in) :: what
    write(*, '(a)') 'check FAIL: ' // what // ' failed'
    write(error_unit, '(a)') what // ' failed: ' // pb_status_name(ierr) // ': ' // &
                             pb_last_error_message()
    stop 1
  end subroutine fail_call

  !> dp/dx = S integrated from the outlet (p = 0) to the inlet, face by face: p(0:n), n =
  !> size(source) cells of width dx.
  subroutine integrate_from_outlet(source, dx, p)
    real(c_double), intent(in) :: source(:), dx
    real(c_double), intent(out) :: p(0:)
    integer :: i, n
    n = size(source)
    p(n) = 0
    do i = n, 1, -1
      p(i - 1) = p(i) - source(i) * dx
    end do
  end subroutine integrate_from_outlet

  !> The column of n cells (n a multiple of 3) whose middle third is a bed of spheres of
  !> d_mean, bed cell k having the width bed_sigma(k): one pb_phi_model_closure_cells() call
  !> for all bed cells, the DarcyForchheimer source, and the pressure integrated from the
  !> outlet. Returns the total pressure drop p(inlet) - p(outlet) and, per bed cell, the
  !> OpenFOAM d and f and the porosity.
  subroutine segregated_column(model, n, bed_sigma, dp, bed_d, bed_f, bed_porosity)
    type(pb_phi_model), intent(in) :: model
    integer, intent(in) :: n
    real(c_double), intent(in) :: bed_sigma(:)
    real(c_double), intent(out) :: dp
    real(c_double), intent(out) :: bed_d(:), bed_f(:), bed_porosity(:)
    real(c_double), allocatable :: cell_d_mean(:), src(:), pressure(:)
    integer(c_int32_t), allocatable :: cell_flags(:)
    integer :: m, first

    m = size(bed_sigma)            ! n / 3 bed cells
    first = n / 3                  ! the cells before the bed
    allocate(cell_d_mean(m), cell_flags(m), src(n), pressure(0:n))
    cell_d_mean = d_mean
    ! Every bed cell at once: OpenFOAM's d and f and the porosity of its distribution.
    call pb_phi_model_closure_cells(model, PB_LAW_ERGUN, cell_d_mean, bed_sigma, 0, bed_d, &
                                    bed_f, bed_porosity, cell_flags, ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_closure_cells')
    if (any(cell_flags /= 0)) then
      write(*, '(a)') 'check FAIL: pb_phi_model_closure_cells flagged a cell'
      n_failed = n_failed + 1
    end if
    src = 0
    src(first + 1:first + m) = -(mu * bed_d + rho * abs(velocity) * bed_f / 2) * velocity
    call integrate_from_outlet(src, length / n, pressure)
    dp = pressure(0) - pressure(n)
  end subroutine segregated_column

  !> -dp/dx = A(sigma) mu U + B(sigma) rho U^2 from one pb_phi_model_closure() call.
  function gradient_at(model, s) result(g)
    type(pb_phi_model), intent(in) :: model
    real(c_double), intent(in) :: s
    real(c_double) :: g
    real(c_double) :: values(PB_CLOSURE_COUNT)

    call pb_phi_model_closure(model, PB_LAW_ERGUN, d_mean, s, 0, mu, rho, velocity, values, &
                              ierr=ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_closure')
    g = values(PB_CLOSURE_A) * mu * velocity + values(PB_CLOSURE_B) * rho * velocity**2
  end function gradient_at

  !> The graded bed's sigma [m] at the distance x [m] from its inlet (bed length l_bed).
  pure function graded_sigma(x, l_bed) result(s)
    real(c_double), intent(in) :: x, l_bed
    real(c_double) :: s
    s = sigma_in + (sigma_out - sigma_in) * x / l_bed
  end function graded_sigma

  !> The pressure drop of the graded bed, the integral over [0, l_bed] of -dp/dx(sigma(x)), by
  !> composite 5-point Gauss-Legendre quadrature on `panels` panels: exact for polynomials of
  !> degree 9 on each panel, so for this smooth integrand its error is of order panel^10.
  function graded_quadrature(model, l_bed, panels) result(integral)
    type(pb_phi_model), intent(in) :: model
    real(c_double), intent(in) :: l_bed
    integer, intent(in) :: panels
    real(c_double) :: integral
    real(c_double) :: nodes(5), weights(5), width, centre, r
    integer :: j, k

    ! The 5-point rule on [-1, 1], from its closed form.
    r = 2 * sqrt(10.0_c_double / 7)
    nodes = [-sqrt(5 + r) / 3, -sqrt(5 - r) / 3, 0.0_c_double, sqrt(5 - r) / 3, sqrt(5 + r) / 3]
    weights = [(322 - 13 * sqrt(70.0_c_double)) / 900, (322 + 13 * sqrt(70.0_c_double)) / 900, &
               128.0_c_double / 225, (322 + 13 * sqrt(70.0_c_double)) / 900, &
               (322 - 13 * sqrt(70.0_c_double)) / 900]
    width = l_bed / panels
    integral = 0
    do k = 1, panels
      centre = (k - 0.5_c_double) * width
      do j = 1, 5
        integral = integral + weights(j) * width / 2 * &
                   gradient_at(model, graded_sigma(centre + nodes(j) * width / 2, l_bed))
      end do
    end do
  end function graded_quadrature

  subroutine segregated_beds()
    type(pb_phi_model) :: model
    character(len=4096) :: model_path
    character(len=:), allocatable :: name, origin
    real(c_double) :: setup(PB_PHI_SETUP_COUNT), x_min, x_max, values(PB_CLOSURE_COUNT)
    real(c_double) :: layer_A(n_layers), layer_B(n_layers), l_layer, l_bed, h
    real(c_double) :: dp_layered, dp_layers, dp_graded(n_levels), err(n_levels), bound(n_levels)
    real(c_double) :: dp_reference, dp_check, g2_max, ratio
    real(c_double), allocatable :: bed_sigma(:), bed_d(:), bed_f(:), bed_porosity(:), g(:)
    integer :: k, level, n, m, per_layer, n_quantities
    integer(c_int32_t) :: n_q

    ! --- the Phi model, read once: a study's model.json, or the paper's functions
    if (command_argument_count() >= 1) then
      call get_command_argument(1, model_path)
      call pb_phi_model_load(trim(model_path), model, ierr)
      if (ierr /= PB_OK) call fail_call('pb_phi_model_load(' // trim(model_path) // ')')
    else
      call pb_phi_model_builtin('paper-A', model, ierr)
      if (ierr /= PB_OK) call fail_call('pb_phi_model_builtin(paper-A)')
    end if
    call pb_phi_model_text(model, PB_PHI_FIELD_NAME, name, ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_text')
    call pb_phi_model_text(model, PB_PHI_FIELD_ORIGIN, origin, ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_text')
    call pb_phi_model_info(model, n_quantities=n_q, x_min=x_min, x_max=x_max, ierr=ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_info')
    n_quantities = n_q
    call pb_phi_model_get_setup(model, setup, ierr)
    if (ierr /= PB_OK) call fail_call('pb_phi_model_get_setup')
    write(*, '(a)') '# segregated beds: Phi model "' // name // '" (' // origin // ')'
    write(*, '(a, i0, a, es12.5e2, a, es12.5e2, a, es12.5e2, a)') '#   ', n_quantities, &
      ' functions of x = sigma/d_mean, fitted on x = ', x_min, ' .. ', x_max, &
      ', reference d_mean = ', setup(PB_PHI_SETUP_D_MEAN), ' m'
    write(*, '(a, f6.3, a, f6.3, a)') '#   used at d_mean = 6.072 mm, sigma = ', &
      1e3_c_double * min(sigma_in, minval(layer_sigma)), ' .. ', &
      1e3_c_double * max(sigma_out, maxval(layer_sigma)), ' mm (Ergun)'

    ! --- (a) the layered bed: 5 layers of n_cells / 15 cells each
    n = n_cells
    m = n / 3
    per_layer = m / n_layers
    l_bed = m * (length / n)
    l_layer = per_layer * (length / n)
    allocate(bed_sigma(m), bed_d(m), bed_f(m), bed_porosity(m))
    do k = 1, m
      bed_sigma(k) = layer_sigma((k - 1) / per_layer + 1)
    end do
    call segregated_column(model, n, bed_sigma, dp_layered, bed_d, bed_f, bed_porosity)
    ! The analytic pressure drop, layer by layer, with the one-cell closure at each sigma.
    dp_layers = 0
    write(*, '(a)') '# layered bed: sigma [mm]  porosity      A [1/m^2]              ' // &
                    'B [1/m]'
    do k = 1, n_layers
      call pb_phi_model_closure(model, PB_LAW_ERGUN, d_mean, layer_sigma(k), 0, mu, rho, &
                                velocity, values, ierr=ierr)
      if (ierr /= PB_OK) call fail_call('pb_phi_model_closure')
      layer_A(k) = values(PB_CLOSURE_A)
      layer_B(k) = values(PB_CLOSURE_B)
      dp_layers = dp_layers + (layer_A(k) * mu * velocity + layer_B(k) * rho * velocity**2) * &
                              l_layer
      write(*, '(a, f6.3, f14.9, 2es23.15e3)') '#              ', 1e3_c_double * layer_sigma(k), &
        values(PB_CLOSURE_POROSITY), layer_A(k), layer_B(k)
      ! The cells of the layer got the same closure from pb_phi_model_closure_cells.
      call check_that('layer ' // char(48 + k) // ': d, f, porosity of its cells = the one-cell ' &
                      // 'closure', all(bed_d((k - 1) * per_layer + 1:k * per_layer) == &
                                        values(PB_CLOSURE_D)) .and. &
                      all(bed_f((k - 1) * per_layer + 1:k * per_layer) == values(PB_CLOSURE_F)) &
                      .and. all(bed_porosity((k - 1) * per_layer + 1:k * per_layer) == &
                                values(PB_CLOSURE_POROSITY)))
    end do
    write(*, '(a, i0, a, i0, a)') '# ', n, ' cells, ', m, ' in the bed'
    write(*, '(a, es23.15e3, a)') 'layered bed: pressure drop, numerical  ', dp_layered, ' Pa'
    write(*, '(a, es23.15e3, a)') 'layered bed: pressure drop, analytic   ', dp_layers, &
      ' Pa   sum (A_i mu U + B_i rho U^2) L_i'
    write(*, '(a, es23.15e3)') 'layered bed: relative difference       ', &
      relative(dp_layered, dp_layers)
    call check('layered bed: numerical pressure drop = sum over the layers', dp_layered, &
               dp_layers)
    deallocate(bed_sigma, bed_d, bed_f, bed_porosity)

    ! --- (b) the graded bed at N, 2N and 4N cells
    dp_reference = graded_quadrature(model, l_bed, 20)
    dp_check = graded_quadrature(model, l_bed, 40)
    write(*, '(a, es23.15e3, a)') 'graded bed: pressure drop, quadrature  ', dp_reference, &
      ' Pa   (Gauss-Legendre, 20 x 5 points)'
    call check_that('graded bed: the quadrature has converged (20 and 40 panels agree to ' // &
                    '1e-12)', relative(dp_check, dp_reference) <= 1e-12_c_double)
    do level = 1, n_levels
      n = n_cells * 2**(level - 1)
      m = n / 3
      h = length / n
      allocate(bed_sigma(m), bed_d(m), bed_f(m), bed_porosity(m), g(m))
      do k = 1, m
        bed_sigma(k) = graded_sigma((k - 0.5_c_double) * h, l_bed)   ! at the cell centre
      end do
      call segregated_column(model, n, bed_sigma, dp_graded(level), bed_d, bed_f, bed_porosity)
      err(level) = dp_graded(level) - dp_reference
      ! The midpoint rule's error is -(l_bed h^2 / 24) g''(xi) for some xi in the bed, g(x) =
      ! -dp/dx = A(sigma(x)) mu U + B(sigma(x)) rho U^2, so |error| <= l_bed h^2 max|g''| / 24.
      ! max|g''| is estimated from the second differences of the cells' own g; the factor 1.25
      ! covers that estimate's error (O(h^2), and the h/2 to the bed's ends it does not reach).
      g = (mu * bed_d + rho * abs(velocity) * bed_f / 2) * velocity
      g2_max = maxval(abs(g(3:m) - 2 * g(2:m - 1) + g(1:m - 2))) / h**2
      bound(level) = 1.25_c_double * l_bed * h**2 * g2_max / 24
      write(*, '(a, i5, a, es23.15e3, a, es10.3e2, a, es10.3e2, a)') 'graded bed: ', n, &
        ' cells: pressure drop ', dp_graded(level), ' Pa, error ', err(level) / dp_reference, &
        ' (bound ', bound(level) / dp_reference, ', relative)'
      call check_that('graded bed: |error| <= l_bed h^2 max|g''''| / 24 at ' // &
                      trim(int_text(n)) // ' cells', abs(err(level)) <= bound(level))
      call check_that('graded bed: every cell has a porosity in (0, 1) and a finite d', &
                      all(bed_porosity > 0 .and. bed_porosity < 1) .and. &
                      .not. any(ieee_is_nan(bed_d)))
      deallocate(bed_sigma, bed_d, bed_f, bed_porosity, g)
    end do
    do level = 2, n_levels
      ratio = err(level - 1) / err(level)
      write(*, '(a, i0, a, i0, a, f8.5)') 'graded bed: error ratio ', n_cells * 2**(level - 2), &
        ' / ', n_cells * 2**(level - 1), ' cells = ', ratio
      call check_that('graded bed: second-order convergence (ratio in [3.5, 4.5])', &
                      ratio >= 3.5_c_double .and. ratio <= 4.5_c_double)
    end do
    call pb_phi_model_destroy(model)
  end subroutine segregated_beds

  function int_text(i) result(s)
    integer, intent(in) :: i
    character(len=16) :: s
    write(s, '(i0)') i
  end function int_text

end program porebed_example_darcy_forchheimer_1d
