/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Symbol prefix: flexjac_threed_   (written with CasADi 3.8.2)
 * ABI: int NAME(const double** arg, double** res, long long* iw, double* w, int mem);
 *   arg[i] -> input vector i, res[0] -> the single output vector (row-major
 *   for matrices); iw/w are caller-owned work (sizes NAME_SZ_IW/NAME_SZ_W,
 *   0 for every function here); no allocation, no mutable static state.
 *   Path codes and the status logic of the pipeline: flexjac_decide.h.
 * Functions (operations = CasADi instructions):
 *   flexjac_threed_pipeline(wrist_pose[7], tip_pose[7], length[1], sign_hint[3]) -> [J_xx, J_xy, J_xz, J_yx, J_yy, J_yz, J_zx, J_zy, J_zz, W_xx, W_xy, W_xz, W_yx, W_yy, W_yz, W_zx, W_zy, W_zz, W_reg_xx, W_reg_xy, W_reg_xz, W_reg_yx, W_reg_yy, W_reg_yz, W_reg_zx, W_reg_zy, W_reg_zz, J_tip_held_xx, J_tip_held_xy, J_tip_held_xz, J_tip_held_yx, J_tip_held_yy, J_tip_held_yz, J_tip_held_zx, J_tip_held_zy, J_tip_held_zz, W_tip_held_xx, W_tip_held_xy, W_tip_held_xz, W_tip_held_yx, W_tip_held_yy, W_tip_held_yz, W_tip_held_zx, W_tip_held_zy, W_tip_held_zz, port_arc_length, port_force_over_ei, port_x, port_y, port_z, plane_normal_x, plane_normal_y, plane_normal_z, chord_direction_x, chord_direction_y, chord_direction_z, in_plane_normal_x, in_plane_normal_y, in_plane_normal_z, plane_residual, plane_definition, twist, slope_difference, port_deflection, wrist_tangent_along_chord, tip_tangent_along_chord, hint_off_shaft]
 *     6-DoF poses -> J (F_p/EI held), W, W_reg, J and W (F_t/EI held), the estimate; the plane by least squares (derive/threed).  (1224 operations)
 *   flexjac_threed_pipeline_jacobian(wrist_pose[7], tip_pose[7], length[1], sign_hint[3]) -> [J_xx, J_xy, J_xz, J_yx, J_yy, J_yz, J_zx, J_zy, J_zz, port_arc_length, slope_difference, plane_residual, twist, wrist_tangent_along_chord, tip_tangent_along_chord, hint_off_shaft]
 *     The pipeline's J (F_p/EI held) and the decisions' inputs only: the single-call path of the C API.  (759 operations)
 *   flexjac_threed_forward_port_force(wrist_position[3], port_position[3], load_direction[3], force_over_ei[1], length[1], wrist_roll[1]) -> [tip_x, tip_y, tip_z, tip_qx, tip_qy, tip_qz, tip_qw, wrist_qx, wrist_qy, wrist_qz, wrist_qw, port_arc_length, residual_eq18]
 *     3-D forward model, port fixed, F_p/EI given: eq. (18) by Newton, then the tip pose and the wrist quaternion (derive/threed/forward3d.py).  (912 operations)
 *   flexjac_threed_forward_tip_force(wrist_position[3], port_position[3], load_direction[3], force_over_ei[1], length[1], wrist_roll[1]) -> [tip_x, tip_y, tip_z, tip_qx, tip_qy, tip_qz, tip_qw, wrist_qx, wrist_qy, wrist_qz, wrist_qw, port_arc_length, residual_eq18]
 *     As forward_port_force with F_t/EI given (F_t L = F_p a).  (831 operations)
 *   flexjac_threed_lever_jacobian(wrist_position[3], port_position[3], length[1]) -> [J_xx, J_xy, J_xz, J_yx, J_yy, J_yz, J_zx, J_zy, J_zz, W_xx, W_xy, W_xz, W_yx, W_yy, W_yz, W_zx, W_zy, W_zz]
 *     The 3-D lever about the port (eq. 17 in 3-D): J and W, row-major.  (71 operations)
 */
#ifdef __cplusplus
extern "C" {
#endif

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

int flexjac_threed_pipeline(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_threed_pipeline_checkout(void);
void flexjac_threed_pipeline_release(int mem);
void flexjac_threed_pipeline_incref(void);
void flexjac_threed_pipeline_decref(void);
casadi_int flexjac_threed_pipeline_n_in(void);
casadi_int flexjac_threed_pipeline_n_out(void);
casadi_real flexjac_threed_pipeline_default_in(casadi_int i);
const char* flexjac_threed_pipeline_name_in(casadi_int i);
const char* flexjac_threed_pipeline_name_out(casadi_int i);
const casadi_int* flexjac_threed_pipeline_sparsity_in(casadi_int i);
const casadi_int* flexjac_threed_pipeline_sparsity_out(casadi_int i);
int flexjac_threed_pipeline_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_threed_pipeline_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_threed_pipeline_SZ_ARG 4
#define flexjac_threed_pipeline_SZ_RES 1
#define flexjac_threed_pipeline_SZ_IW 0
#define flexjac_threed_pipeline_SZ_W 0
int flexjac_threed_pipeline_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_threed_pipeline_jacobian_checkout(void);
void flexjac_threed_pipeline_jacobian_release(int mem);
void flexjac_threed_pipeline_jacobian_incref(void);
void flexjac_threed_pipeline_jacobian_decref(void);
casadi_int flexjac_threed_pipeline_jacobian_n_in(void);
casadi_int flexjac_threed_pipeline_jacobian_n_out(void);
casadi_real flexjac_threed_pipeline_jacobian_default_in(casadi_int i);
const char* flexjac_threed_pipeline_jacobian_name_in(casadi_int i);
const char* flexjac_threed_pipeline_jacobian_name_out(casadi_int i);
const casadi_int* flexjac_threed_pipeline_jacobian_sparsity_in(casadi_int i);
const casadi_int* flexjac_threed_pipeline_jacobian_sparsity_out(casadi_int i);
int flexjac_threed_pipeline_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_threed_pipeline_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_threed_pipeline_jacobian_SZ_ARG 4
#define flexjac_threed_pipeline_jacobian_SZ_RES 1
#define flexjac_threed_pipeline_jacobian_SZ_IW 0
#define flexjac_threed_pipeline_jacobian_SZ_W 0
int flexjac_threed_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_threed_forward_port_force_checkout(void);
void flexjac_threed_forward_port_force_release(int mem);
void flexjac_threed_forward_port_force_incref(void);
void flexjac_threed_forward_port_force_decref(void);
casadi_int flexjac_threed_forward_port_force_n_in(void);
casadi_int flexjac_threed_forward_port_force_n_out(void);
casadi_real flexjac_threed_forward_port_force_default_in(casadi_int i);
const char* flexjac_threed_forward_port_force_name_in(casadi_int i);
const char* flexjac_threed_forward_port_force_name_out(casadi_int i);
const casadi_int* flexjac_threed_forward_port_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_threed_forward_port_force_sparsity_out(casadi_int i);
int flexjac_threed_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_threed_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_threed_forward_port_force_SZ_ARG 6
#define flexjac_threed_forward_port_force_SZ_RES 1
#define flexjac_threed_forward_port_force_SZ_IW 0
#define flexjac_threed_forward_port_force_SZ_W 0
int flexjac_threed_forward_tip_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_threed_forward_tip_force_checkout(void);
void flexjac_threed_forward_tip_force_release(int mem);
void flexjac_threed_forward_tip_force_incref(void);
void flexjac_threed_forward_tip_force_decref(void);
casadi_int flexjac_threed_forward_tip_force_n_in(void);
casadi_int flexjac_threed_forward_tip_force_n_out(void);
casadi_real flexjac_threed_forward_tip_force_default_in(casadi_int i);
const char* flexjac_threed_forward_tip_force_name_in(casadi_int i);
const char* flexjac_threed_forward_tip_force_name_out(casadi_int i);
const casadi_int* flexjac_threed_forward_tip_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_threed_forward_tip_force_sparsity_out(casadi_int i);
int flexjac_threed_forward_tip_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_threed_forward_tip_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_threed_forward_tip_force_SZ_ARG 6
#define flexjac_threed_forward_tip_force_SZ_RES 1
#define flexjac_threed_forward_tip_force_SZ_IW 0
#define flexjac_threed_forward_tip_force_SZ_W 0
int flexjac_threed_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_threed_lever_jacobian_checkout(void);
void flexjac_threed_lever_jacobian_release(int mem);
void flexjac_threed_lever_jacobian_incref(void);
void flexjac_threed_lever_jacobian_decref(void);
casadi_int flexjac_threed_lever_jacobian_n_in(void);
casadi_int flexjac_threed_lever_jacobian_n_out(void);
casadi_real flexjac_threed_lever_jacobian_default_in(casadi_int i);
const char* flexjac_threed_lever_jacobian_name_in(casadi_int i);
const char* flexjac_threed_lever_jacobian_name_out(casadi_int i);
const casadi_int* flexjac_threed_lever_jacobian_sparsity_in(casadi_int i);
const casadi_int* flexjac_threed_lever_jacobian_sparsity_out(casadi_int i);
int flexjac_threed_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_threed_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_threed_lever_jacobian_SZ_ARG 3
#define flexjac_threed_lever_jacobian_SZ_RES 1
#define flexjac_threed_lever_jacobian_SZ_IW 0
#define flexjac_threed_lever_jacobian_SZ_W 0
void flexjac_threed__casadi_version(int* major, int* minor, int* patch);
int flexjac_threed__casadi_int_size(void);
int flexjac_threed__casadi_real_size(void);
/* Every function of this file, for X-macro tables. */
#ifndef FLEXJAC_THREED_H_INCLUDED
#define FLEXJAC_THREED_H_INCLUDED
#define flexjac_threed_FUNCTION_LIST(X) X(flexjac_threed_pipeline) X(flexjac_threed_pipeline_jacobian) X(flexjac_threed_forward_port_force) X(flexjac_threed_forward_tip_force) X(flexjac_threed_lever_jacobian)
#ifdef __cplusplus
} /* extern "C" */
#endif
#endif /* FLEXJAC_THREED_H_INCLUDED */
