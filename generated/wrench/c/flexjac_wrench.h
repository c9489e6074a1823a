/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Symbol prefix: flexjac_wrench_   (written with CasADi 3.8.2)
 * ABI: int NAME(const double** arg, double** res, long long* iw, double* w, int mem);
 *   arg[i] -> input vector i, res[0] -> the single output vector (row-major
 *   for matrices); iw/w are caller-owned work (sizes NAME_SZ_IW/NAME_SZ_W,
 *   0 for every function here); no allocation, no mutable static state.
 *   Path codes and the status logic of the pipeline: flexjac_decide.h.
 * Derivatives for casadi.external (named fwd1_NAME, adj1_NAME as it expects):
 *   fwd1_NAME(inputs, out, input seeds) -> forward derivative of out;
 *   adj1_NAME(inputs, out, seed of out) -> one adjoint per input; for the
 *   functions whose name ends in estimate, flexion_jacobian, forward_port_force, lever_jacobian.
 * Functions (operations = CasADi instructions):
 *   flexjac_wrench_pinned_inversion(wrist_pose[3], wrist_wrench[3], port_position[2], length[1], ei[1]) -> [J11, J12, J21, J22, port_arc_length, port_force_over_ei, port_force, port_deflection, chord_angle, tip_x, tip_y, tip_angle, tip_force_x, tip_force_y, tip_force_axial, wrist_angle_residual, residual_eq18, residual_force]
 *     Wrist pose + wrist wrench + calibrated port -> a, F_p/EI, the loads, the tip pose and J_i (pinned wrist; F_p/EI in closed form given a, Newton on eq. 18 in a).  (325 operations)
 *   flexjac_wrench_clamped_inversion(wrist_pose[3], wrist_wrench[3], port_position[2], length[1], ei[1]) -> [port_arc_length, port_force_over_ei, tip_force_over_ei, port_force, tip_force_normal, clamp_moment, tip_x, tip_y, tip_angle, tip_force_x, tip_force_y, port_lateral_residual, port_deflection]
 *     Clamped wrist (wrist_clamp): a along the clamp, F_p and F_t from the wrench with its clamp moment, the tip pose, the port's lateral residual.  (111 operations)
 *   flexjac_wrench_fuse(wrist_pose[3], tip_pose[3], wrist_wrench[3], port_position[2], weights[11], length[1], ei[1], start[5]) -> [x_w, y_w, chord_angle, port_arc_length, port_force_over_ei, J11, J12, J21, J22, info_00, info_01, info_02, info_03, info_04, info_10, info_11, info_12, info_13, info_14, info_20, info_21, info_22, info_23, info_24, info_30, info_31, info_32, info_33, info_34, info_40, info_41, info_42, info_43, info_44, dJ0_d0, dJ0_d1, dJ0_d2, dJ0_d3, dJ0_d4, dJ1_d0, dJ1_d1, dJ1_d2, dJ1_d3, dJ1_d4, dJ2_d0, dJ2_d1, dJ2_d2, dJ2_d3, dJ2_d4, dJ3_d0, dJ3_d1, dJ3_d2, dJ3_d3, dJ3_d4, port_x, port_y, tip_x, tip_y, tip_angle, wrist_angle, port_force, dport_x_d0, dport_x_d1, dport_x_d2, dport_x_d3, dport_x_d4, dport_y_d0, dport_y_d1, dport_y_d2, dport_y_d3, dport_y_d4, dtip_x_d0, dtip_x_d1, dtip_x_d2, dtip_x_d3, dtip_x_d4, dtip_y_d0, dtip_y_d1, dtip_y_d2, dtip_y_d3, dtip_y_d4, dtip_angle_d0, dtip_angle_d1, dtip_angle_d2, dtip_angle_d3, dtip_angle_d4, dwrist_angle_d0, dwrist_angle_d1, dwrist_angle_d2, dwrist_angle_d3, dwrist_angle_d4, dport_force_d0, dport_force_d1, dport_force_d2, dport_force_d3, dport_force_d4, chi2, last_step]
 *     Weighted least squares over (x_w, y_w, phi, a, F_p/EI) from any sensor subset (10 Gauss-Newton steps from 'start'); J, information matrix, sensitivities.  (7233 operations)
 *   flexjac_wrench_information(wrist_pose[3], tip_pose[3], wrist_wrench[3], port_position[2], weights[11], length[1], ei[1], start[5]) -> [info_00, info_01, info_02, info_03, info_04, info_10, info_11, info_12, info_13, info_14, info_20, info_21, info_22, info_23, info_24, info_30, info_31, info_32, info_33, info_34, info_40, info_41, info_42, info_43, info_44]
 *     The information matrix H^T W H of the fused sensors at 'start' (row-major 5 x 5): singular when the subset cannot determine the model.  (293 operations)
 *   flexjac_wrench_fuse_clamped(wrist_pose[3], tip_pose[3], wrist_wrench[3], port_position[2], weights[11], length[1], ei[1], start[6]) -> [x_w, y_w, wrist_angle, port_arc_length, port_force_over_ei, tip_force_over_ei, info_00, info_01, info_02, info_03, info_04, info_05, info_10, info_11, info_12, info_13, info_14, info_15, info_20, info_21, info_22, info_23, info_24, info_25, info_30, info_31, info_32, info_33, info_34, info_35, info_40, info_41, info_42, info_43, info_44, info_45, info_50, info_51, info_52, info_53, info_54, info_55, port_x, port_y, tip_x, tip_y, tip_angle, port_force, tip_force, clamp_moment, dport_x_d0, dport_x_d1, dport_x_d2, dport_x_d3, dport_x_d4, dport_x_d5, dport_y_d0, dport_y_d1, dport_y_d2, dport_y_d3, dport_y_d4, dport_y_d5, dtip_x_d0, dtip_x_d1, dtip_x_d2, dtip_x_d3, dtip_x_d4, dtip_x_d5, dtip_y_d0, dtip_y_d1, dtip_y_d2, dtip_y_d3, dtip_y_d4, dtip_y_d5, dtip_angle_d0, dtip_angle_d1, dtip_angle_d2, dtip_angle_d3, dtip_angle_d4, dtip_angle_d5, dport_force_d0, dport_force_d1, dport_force_d2, dport_force_d3, dport_force_d4, dport_force_d5, dtip_force_d0, dtip_force_d1, dtip_force_d2, dtip_force_d3, dtip_force_d4, dtip_force_d5, dclamp_moment_d0, dclamp_moment_d1, dclamp_moment_d2, dclamp_moment_d3, dclamp_moment_d4, dclamp_moment_d5, chi2, last_step]
 *     The clamped wrist (wrist_clamp, mz_w the clamp moment): weighted least squares over (x_w, y_w, theta_w, a, F_p/EI, F_t/EI), 10 Gauss-Newton steps from 'start'; information matrix, derived quantities and their sensitivities.  (11239 operations)
 *   flexjac_wrench_information_clamped(wrist_pose[3], tip_pose[3], wrist_wrench[3], port_position[2], weights[11], length[1], ei[1], start[6]) -> [info_00, info_01, info_02, info_03, info_04, info_05, info_10, info_11, info_12, info_13, info_14, info_15, info_20, info_21, info_22, info_23, info_24, info_25, info_30, info_31, info_32, info_33, info_34, info_35, info_40, info_41, info_42, info_43, info_44, info_45, info_50, info_51, info_52, info_53, info_54, info_55]
 *     The clamped model's information matrix at 'start' (row-major 6 x 6).  (465 operations)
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

int flexjac_wrench_pinned_inversion(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_pinned_inversion_checkout(void);
void flexjac_wrench_pinned_inversion_release(int mem);
void flexjac_wrench_pinned_inversion_incref(void);
void flexjac_wrench_pinned_inversion_decref(void);
casadi_int flexjac_wrench_pinned_inversion_n_in(void);
casadi_int flexjac_wrench_pinned_inversion_n_out(void);
casadi_real flexjac_wrench_pinned_inversion_default_in(casadi_int i);
const char* flexjac_wrench_pinned_inversion_name_in(casadi_int i);
const char* flexjac_wrench_pinned_inversion_name_out(casadi_int i);
const casadi_int* flexjac_wrench_pinned_inversion_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_pinned_inversion_sparsity_out(casadi_int i);
int flexjac_wrench_pinned_inversion_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_pinned_inversion_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_pinned_inversion_SZ_ARG 5
#define flexjac_wrench_pinned_inversion_SZ_RES 1
#define flexjac_wrench_pinned_inversion_SZ_IW 0
#define flexjac_wrench_pinned_inversion_SZ_W 0
int flexjac_wrench_clamped_inversion(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_clamped_inversion_checkout(void);
void flexjac_wrench_clamped_inversion_release(int mem);
void flexjac_wrench_clamped_inversion_incref(void);
void flexjac_wrench_clamped_inversion_decref(void);
casadi_int flexjac_wrench_clamped_inversion_n_in(void);
casadi_int flexjac_wrench_clamped_inversion_n_out(void);
casadi_real flexjac_wrench_clamped_inversion_default_in(casadi_int i);
const char* flexjac_wrench_clamped_inversion_name_in(casadi_int i);
const char* flexjac_wrench_clamped_inversion_name_out(casadi_int i);
const casadi_int* flexjac_wrench_clamped_inversion_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_clamped_inversion_sparsity_out(casadi_int i);
int flexjac_wrench_clamped_inversion_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_clamped_inversion_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_clamped_inversion_SZ_ARG 5
#define flexjac_wrench_clamped_inversion_SZ_RES 1
#define flexjac_wrench_clamped_inversion_SZ_IW 0
#define flexjac_wrench_clamped_inversion_SZ_W 0
int flexjac_wrench_fuse(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_fuse_checkout(void);
void flexjac_wrench_fuse_release(int mem);
void flexjac_wrench_fuse_incref(void);
void flexjac_wrench_fuse_decref(void);
casadi_int flexjac_wrench_fuse_n_in(void);
casadi_int flexjac_wrench_fuse_n_out(void);
casadi_real flexjac_wrench_fuse_default_in(casadi_int i);
const char* flexjac_wrench_fuse_name_in(casadi_int i);
const char* flexjac_wrench_fuse_name_out(casadi_int i);
const casadi_int* flexjac_wrench_fuse_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_fuse_sparsity_out(casadi_int i);
int flexjac_wrench_fuse_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_fuse_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_fuse_SZ_ARG 8
#define flexjac_wrench_fuse_SZ_RES 1
#define flexjac_wrench_fuse_SZ_IW 0
#define flexjac_wrench_fuse_SZ_W 0
int flexjac_wrench_information(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_information_checkout(void);
void flexjac_wrench_information_release(int mem);
void flexjac_wrench_information_incref(void);
void flexjac_wrench_information_decref(void);
casadi_int flexjac_wrench_information_n_in(void);
casadi_int flexjac_wrench_information_n_out(void);
casadi_real flexjac_wrench_information_default_in(casadi_int i);
const char* flexjac_wrench_information_name_in(casadi_int i);
const char* flexjac_wrench_information_name_out(casadi_int i);
const casadi_int* flexjac_wrench_information_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_information_sparsity_out(casadi_int i);
int flexjac_wrench_information_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_information_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_information_SZ_ARG 8
#define flexjac_wrench_information_SZ_RES 1
#define flexjac_wrench_information_SZ_IW 0
#define flexjac_wrench_information_SZ_W 0
int flexjac_wrench_fuse_clamped(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_fuse_clamped_checkout(void);
void flexjac_wrench_fuse_clamped_release(int mem);
void flexjac_wrench_fuse_clamped_incref(void);
void flexjac_wrench_fuse_clamped_decref(void);
casadi_int flexjac_wrench_fuse_clamped_n_in(void);
casadi_int flexjac_wrench_fuse_clamped_n_out(void);
casadi_real flexjac_wrench_fuse_clamped_default_in(casadi_int i);
const char* flexjac_wrench_fuse_clamped_name_in(casadi_int i);
const char* flexjac_wrench_fuse_clamped_name_out(casadi_int i);
const casadi_int* flexjac_wrench_fuse_clamped_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_fuse_clamped_sparsity_out(casadi_int i);
int flexjac_wrench_fuse_clamped_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_fuse_clamped_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_fuse_clamped_SZ_ARG 8
#define flexjac_wrench_fuse_clamped_SZ_RES 1
#define flexjac_wrench_fuse_clamped_SZ_IW 0
#define flexjac_wrench_fuse_clamped_SZ_W 0
int flexjac_wrench_information_clamped(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_wrench_information_clamped_checkout(void);
void flexjac_wrench_information_clamped_release(int mem);
void flexjac_wrench_information_clamped_incref(void);
void flexjac_wrench_information_clamped_decref(void);
casadi_int flexjac_wrench_information_clamped_n_in(void);
casadi_int flexjac_wrench_information_clamped_n_out(void);
casadi_real flexjac_wrench_information_clamped_default_in(casadi_int i);
const char* flexjac_wrench_information_clamped_name_in(casadi_int i);
const char* flexjac_wrench_information_clamped_name_out(casadi_int i);
const casadi_int* flexjac_wrench_information_clamped_sparsity_in(casadi_int i);
const casadi_int* flexjac_wrench_information_clamped_sparsity_out(casadi_int i);
int flexjac_wrench_information_clamped_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_wrench_information_clamped_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_wrench_information_clamped_SZ_ARG 8
#define flexjac_wrench_information_clamped_SZ_RES 1
#define flexjac_wrench_information_clamped_SZ_IW 0
#define flexjac_wrench_information_clamped_SZ_W 0
void flexjac_wrench__casadi_version(int* major, int* minor, int* patch);
int flexjac_wrench__casadi_int_size(void);
int flexjac_wrench__casadi_real_size(void);
/* Every function of this file, for X-macro tables. */
#ifndef FLEXJAC_WRENCH_H_INCLUDED
#define FLEXJAC_WRENCH_H_INCLUDED
#define flexjac_wrench_FUNCTION_LIST(X) X(flexjac_wrench_pinned_inversion) X(flexjac_wrench_clamped_inversion) X(flexjac_wrench_fuse) X(flexjac_wrench_information) X(flexjac_wrench_fuse_clamped) X(flexjac_wrench_information_clamped)
#ifdef __cplusplus
} /* extern "C" */
#endif
#endif /* FLEXJAC_WRENCH_H_INCLUDED */
