!> Geometric tortuosity of a packed bed by the Path Tracking Method, from Fortran.
!>
!> Packs N = 500 spheres of the paper's Gaussian distribution (d_e = 6.072 mm, sigma = 0.3 mm,
!> 101 fractions, counts rounded to exactly N) by the Radius Expansion Method to porosity 0.45
!> (seed 3, as generate_bed.f90), or reads a bed from a CSV file instead, then traces one path
!> from each start point of a 100 x 100 grid on the bottom plane to the top plane (the paper's
!> Regular Grid Method, rule set S0, paths along z, polylines kept) with a progress callback.
!> It prints the summary as "key = value unit", the tau map coarsened to 10 x 10 cells (rows
!> from the largest y down, as on a plan view), the path of the most tortuous start point, and
!> the mean tau of every named rule set. With --out PREFIX it also writes the tau map as CSV
!> (PREFIX.csv), as an SVG heat map (PREFIX.svg) and the paths as VTK polylines for ParaView
!> (PREFIX.vtk).
!>
!> Every call's status is checked, and the mean of the map must equal the summary's tau_mean;
!> on a failure the program prints the library's message ("check FAIL: ...") and stops with
!> status 1.
!>
!> Usage: porebed_example_fortran_tortuosity [--out PREFIX] [bed.csv]

! The progress callback: prints the stage each time the run passes another quarter.
module tortuosity_progress
  use, intrinsic :: iso_c_binding, only: c_ptr, c_double, c_int32_t, c_associated, c_f_pointer
  use porebed, only: pb_c_string
  implicit none
  private
  public :: print_progress

contains

  !> `user` points to the default integer holding the next quarter to report (0..4).
  function print_progress(user, fraction, stage) bind(C) result(cancel)
    type(c_ptr), value :: user
    real(c_double), value :: fraction
    type(c_ptr), value :: stage
    integer(c_int32_t) :: cancel
    integer, pointer :: next_quarter

    cancel = 0  ! never cancel; a non-zero value would end the grid with PB_ERR_CANCELLED
    if (.not. c_associated(user)) return
    call c_f_pointer(user, next_quarter)
    if (fraction * 4 >= next_quarter) then
      write(*, '(a, i3, a)') '# progress ', nint(100 * fraction), ' % (' // &
                             pb_c_string(stage) // ')'
      next_quarter = floor(fraction * 4) + 1
    end if
  end function print_progress

end module tortuosity_progress

program porebed_example_fortran_tortuosity
  use, intrinsic :: iso_c_binding, only: c_double, c_int32_t, c_int64_t, c_loc
  use, intrinsic :: iso_fortran_env, only: error_unit
  use porebed
  use tortuosity_progress, only: print_progress
  implicit none

  real(c_double), parameter :: d_mean = 6.072e-3_c_double  ! [m]
  real(c_double), parameter :: sigma = 0.3e-3_c_double     ! [m]
  integer(c_int32_t), parameter :: n_fractions = 101
  integer(c_int64_t), parameter :: n_spheres = 500
  real(c_double), parameter :: porosity = 0.45_c_double
  integer(c_int32_t), parameter :: nx = 100, ny = 100      ! the paper's grid
  integer(c_int32_t), parameter :: coarse = 10             ! cells of the printed map

  type(pb_psd) :: psd
  type(pb_bed) :: bed
  type(pb_rem_options) :: rem
  type(pb_ptm_options) :: options
  type(pb_ptm_result) :: result
  real(c_double) :: report(PB_REM_REPORT_COUNT), summary(PB_PTM_SUMMARY_COUNT), mean
  real(c_double), allocatable :: tau(:, :), points(:, :), length(:)
  integer(c_int64_t), allocatable :: triangles(:, :)
  integer(c_int64_t) :: n
  integer(c_int32_t) :: ierr, i, worst(2)
  integer, target :: next_quarter
  character(len=4096) :: arg, bed_path, prefix
  integer :: k, length_arg

  write(*, '(a)') 'porebed ' // pb_version_string() // &
                  ' (Fortran example: geometric tortuosity, Path Tracking Method)'

  ! --- arguments: [--out PREFIX] [bed.csv]
  bed_path = ''
  prefix = ''
  k = 1
  do while (k <= command_argument_count())
    call get_command_argument(k, arg, length_arg)
    if (length_arg > len(arg)) call fail('an argument is too long')
    if (arg == '--out') then
      k = k + 1
      call get_command_argument(k, prefix, length_arg)
      if (k > command_argument_count() .or. length_arg == 0) call fail('--out needs a prefix')
      if (length_arg > len(prefix) - 4) call fail('the prefix is too long')
    else
      bed_path = arg
    end if
    k = k + 1
  end do

  ! --- the bed: read, or packed by the Radius Expansion Method
  if (len_trim(bed_path) > 0) then
    call pb_bed_read_csv(bed_path, bed, ierr)
    call check('pb_bed_read_csv')
  else
    call pb_psd_create_gaussian(d_mean, sigma, n_fractions, n_spheres, &
                                PB_COUNTS_LARGEST_REMAINDER, 0, psd, ierr)
    call check('pb_psd_create_gaussian')
    call pb_bed_create_from_distribution(psd, porosity, bed, ierr)
    call check('pb_bed_create_from_distribution')
    call pb_psd_destroy(psd)
    call pb_rem_options_create(rem, ierr)
    call check('pb_rem_options_create')
    call pb_rem_options_set(rem, 'seed', 3.0_c_double, ierr)
    call check('pb_rem_options_set(seed)')
    call pb_rem_run(bed, porosity, report, rem, ierr=ierr)
    call check('pb_rem_run')
    call pb_rem_options_destroy(rem)
    write(*, '(a, f8.5)') '# bed packed by the Radius Expansion Method to porosity ', &
                          report(PB_REM_POROSITY)
  end if
  call pb_bed_info(bed, n=n, ierr=ierr)
  call check('pb_bed_info')
  write(*, '(a, i0, a)') '# ', n, ' spheres'

  ! --- the grid: rule set S0 along z, every path's points kept for the VTK file
  call pb_ptm_options_create(options, ierr)
  call check('pb_ptm_options_create')
  call pb_ptm_options_set_variant(options, 'S0', ierr)
  call check('pb_ptm_options_set_variant(S0)')
  call pb_ptm_options_set(options, 'axis', real(PB_AXIS_Z, c_double), ierr)
  call check('pb_ptm_options_set(axis)')
  call pb_ptm_options_set(options, 'polylines', 1.0_c_double, ierr)
  call check('pb_ptm_options_set(polylines)')

  allocate(tau(nx, ny))
  next_quarter = 0
  call pb_tortuosity_grid(bed, nx, ny, tau, summary, options, result, print_progress, &
                          c_loc(next_quarter), ierr)
  call check('pb_tortuosity_grid')

  write(*, '(a, i0, a, i0, a)') '# summary of the ', nx, ' x ', ny, ' grid (rule set ' // &
                                pb_ptm_options_variant(options) // ')'
  do i = 1, pb_ptm_summary_value_count()
    call print_value(pb_ptm_summary_key(i), summary(i), pb_ptm_summary_unit(i))
  end do
  if (summary(PB_PTM_PATHS_OK) < 1) call fail('no path reached the top plane')
  ! The map holds NaN where a path failed; its mean over the ok paths is the summary's.
  mean = sum(tau, mask=tau == tau) / count(tau == tau)
  if (abs(mean - summary(PB_PTM_TAU_MEAN)) > 1e-12_c_double) &
    call fail('the mean of the tau map differs from summary(PB_PTM_TAU_MEAN)')

  call print_coarse_map()

  ! --- the most tortuous start point: its record and its path
  worst = int(maxloc(tau, mask=tau == tau), c_int32_t)
  allocate(length(int(nx, c_int64_t) * ny), triangles(3, int(nx, c_int64_t) * ny))
  call pb_ptm_result_get_paths(result, length=length, triangles=triangles, ierr=ierr)
  call check('pb_ptm_result_get_paths')
  call pb_ptm_result_polyline(result, worst(1), worst(2), points, ierr)
  call check('pb_ptm_result_polyline')
  k = worst(1) + nx * (worst(2) - 1)  ! the record of start point (i, j)
  write(*, '(a, i0, a, i0, a, f7.4, a, f7.2, a, i0, a, 3(i0, 1x), a)') &
    '# largest tau at start point (', worst(1), ', ', worst(2), '): tau = ', &
    tau(worst(1), worst(2)), ', L_p = ', 1e3_c_double * length(k), ' mm, ', size(points, 2), &
    ' points, first triangle of spheres ', triangles(:, k), '(1-based)'
  write(*, '(a, 3f9.3, a, 3f9.3, a)') '#   from (', 1e3_c_double * points(:, 1), ') mm to (', &
                                      1e3_c_double * points(:, size(points, 2)), ') mm'

  ! --- the named rule sets (only the summary wanted: no map, no result)
  do i = 1, pb_ptm_variant_count()
    call pb_ptm_options_set_variant(options, pb_ptm_variant_name(i), ierr)
    call check('pb_ptm_options_set_variant')
    call pb_ptm_options_set(options, 'polylines', 0.0_c_double, ierr)
    call check('pb_ptm_options_set(polylines)')
    call pb_tortuosity_grid(bed, nx, ny, summary=summary, options=options, ierr=ierr)
    call check('pb_tortuosity_grid (' // pb_ptm_variant_name(i) // ')')
    write(*, '(a, f8.5, a, f8.5, a, i0, a)') '# rule set ' // pb_ptm_variant_name(i) // &
      ': tau_mean = ', summary(PB_PTM_TAU_MEAN), ', tau_core_mean = ', &
      summary(PB_PTM_TAU_CORE_MEAN), ', ', nint(summary(PB_PTM_PATHS_FAILED)), ' failed'
  end do

  ! --- files
  if (len_trim(prefix) > 0) then
    call pb_ptm_result_write_map_csv(result, trim(prefix) // '.csv', ierr)
    call check('pb_ptm_result_write_map_csv')
    call pb_ptm_result_write_heatmap_svg(result, trim(prefix) // '.svg', ierr)
    call check('pb_ptm_result_write_heatmap_svg')
    call pb_ptm_result_write_paths_vtk(result, trim(prefix) // '.vtk', ierr)
    call check('pb_ptm_result_write_paths_vtk')
    write(*, '(a)') '# wrote ' // trim(prefix) // '.csv, .svg and .vtk'
  end if

  call release()

contains

  subroutine print_value(key, value, unit)
    character(len=*), intent(in) :: key, unit
    real(c_double), intent(in) :: value
    character(len=32) :: text
    write(text, '(es24.16e3)') value
    write(*, '(a)') key // ' = ' // trim(adjustl(text)) // trim(' ' // unit)
  end subroutine print_value

  !> The mean tau of coarse x coarse blocks of the map, one line per block row, largest y
  !> (j) first; "  --  " where every path of a block failed.
  subroutine print_coarse_map()
    integer(c_int32_t) :: bi, bj, i0, j0, di, dj
    real(c_double) :: block(nx / coarse, ny / coarse)
    character(len=8 * coarse) :: row

    di = nx / coarse
    dj = ny / coarse
    write(*, '(a, i0, a, i0, a)') '# tau map, mean of blocks of ', di, ' x ', dj, &
                                  ' start points (x to the right, y up)'
    do bj = coarse, 1, -1
      row = ''
      do bi = 1, coarse
        i0 = (bi - 1) * di
        j0 = (bj - 1) * dj
        block = tau(i0 + 1:i0 + di, j0 + 1:j0 + dj)
        if (any(block == block)) then
          write(row(8 * (bi - 1) + 1:8 * bi), '(f8.4)') &
            sum(block, mask=block == block) / count(block == block)
        else
          row(8 * (bi - 1) + 1:8 * bi) = '    --  '
        end if
      end do
      write(*, '(a)') '#' // row
    end do
  end subroutine print_coarse_map

  !> Stop with status 1 and the library's message if the last call failed.
  subroutine check(what)
    character(len=*), intent(in) :: what
    if (ierr == PB_OK) return
    call fail(what // ' failed: ' // pb_status_name(ierr) // ': ' // pb_last_error_message())
  end subroutine check

  subroutine fail(why)
    character(len=*), intent(in) :: why
    write(error_unit, '(a)') 'check FAIL: ' // why
    call release()
    stop 1
  end subroutine fail

  subroutine release()
    ! main-program arrays are never freed implicitly
    if (allocated(tau)) deallocate(tau)
    if (allocated(points)) deallocate(points)
    if (allocated(length)) deallocate(length)
    if (allocated(triangles)) deallocate(triangles)
    call pb_ptm_result_destroy(result)
    call pb_ptm_options_destroy(options)
    call pb_rem_options_destroy(rem)
    call pb_bed_destroy(bed)
    call pb_psd_destroy(psd)
  end subroutine release

end program porebed_example_fortran_tortuosity
