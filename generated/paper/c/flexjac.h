/* GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.
 * Symbol prefix: flexjac_   (written with CasADi 3.8.2)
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
 *   flexjac_estimate(wrist_pose[3], tip_pose[3], length[1]) -> [port_arc_length, port_force_over_ei, port_deflection, port_x, port_y, chord_angle, slope_difference]
 *     Model parameters from the endpoint poses, eqs. (8)-(14).  (70 operations)
 *   flexjac_flexion_jacobian(wrist_pose[3], tip_pose[3], length[1]) -> [J11, J12, J21, J22, port_arc_length, port_force_over_ei, port_deflection, port_x, port_y, chord_angle, slope_difference]
 *     The paper's pipeline: eqs. (8)-(14) then J_i, eq. (5), F_p/EI fixed. Outputs J row-major, then the estimate.  (173 operations)
 *   flexjac_flexion_jacobian_fixed_port_force(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     J_i at a known a, port and F_p/EI fixed (a must satisfy eq. 18).  (123 operations)
 *   flexjac_flexion_jacobian_fixed_tip_force(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     J_i at a known a, port and F_t/EI fixed (a must satisfy eq. 18).  (107 operations)
 *   flexjac_lever_jacobian(wrist_position[2], port_position[2], length[1]) -> [J11, J12, J21, J22]
 *     Rigid lever about the port, eq. (17) in eq. (5).  (30 operations)
 *   flexjac_forward_port_force(wrist_position[2], port_position[2], force_over_ei[1], length[1]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, residual_eq18]
 *     Fixed port, F_p/EI given: eq. (18) by Newton, then (6), (7).  (338 operations)
 *   flexjac_forward_tip_force(wrist_position[2], port_position[2], force_over_ei[1], length[1]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, residual_eq18]
 *     Fixed port, F_t/EI given (F_t L = F_p a): eq. (18), then (6), (7).  (273 operations)
 *   flexjac_motion_error(j_true[4], j_est[4]) -> [motion_error, det_j_est]
 *     ||I - J Jhat^-1||_2 and det(Jhat), eqs. (15)-(16).  (63 operations)
 *   flexjac_beam_shape(x_m[1], port_arc_length[1], port_force_over_ei[1], length[1]) -> [deflection, slope]
 *     y_m(x_m) and y_m'(x_m), eqs. (1)-(3).  (45 operations)
 *   flexjac_predict_pinned(wrist_pose[3], port_position[2], tip_force[2], ei[1], length[1], params[4]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, port_force_over_ei, residual]
 *     Tip pose of a dataset row, pinned wrist, every linear effect of the dataset contract as an input (params = q, beta, kappa, 1/k).  (1352 operations)
 *   flexjac_predict_clamped(wrist_pose[3], port_position[2], tip_force[2], ei[1], length[1], params[4]) -> [tip_x, tip_y, tip_angle, wrist_angle, port_arc_length, port_force_over_ei, residual]
 *     As predict_pinned, with the wrist clamped at the recorded theta_w.  (723 operations)
 *   flexjac_appendix_corrected(wrist_position[2], port_position[2], port_arc_length[1], force_over_ei[1], length[1]) -> [J11, J12, J21, J22]
 *     The appendix Jacobian in its corrected reading (for checks).  (101 operations)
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

int flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_estimate_checkout(void);
void flexjac_estimate_release(int mem);
void flexjac_estimate_incref(void);
void flexjac_estimate_decref(void);
casadi_int flexjac_estimate_n_in(void);
casadi_int flexjac_estimate_n_out(void);
casadi_real flexjac_estimate_default_in(casadi_int i);
const char* flexjac_estimate_name_in(casadi_int i);
const char* flexjac_estimate_name_out(casadi_int i);
const casadi_int* flexjac_estimate_sparsity_in(casadi_int i);
const casadi_int* flexjac_estimate_sparsity_out(casadi_int i);
int flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_estimate_SZ_ARG 3
#define flexjac_estimate_SZ_RES 1
#define flexjac_estimate_SZ_IW 0
#define flexjac_estimate_SZ_W 0
int flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_flexion_jacobian_checkout(void);
void flexjac_flexion_jacobian_release(int mem);
void flexjac_flexion_jacobian_incref(void);
void flexjac_flexion_jacobian_decref(void);
casadi_int flexjac_flexion_jacobian_n_in(void);
casadi_int flexjac_flexion_jacobian_n_out(void);
casadi_real flexjac_flexion_jacobian_default_in(casadi_int i);
const char* flexjac_flexion_jacobian_name_in(casadi_int i);
const char* flexjac_flexion_jacobian_name_out(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_sparsity_in(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_sparsity_out(casadi_int i);
int flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_flexion_jacobian_SZ_ARG 3
#define flexjac_flexion_jacobian_SZ_RES 1
#define flexjac_flexion_jacobian_SZ_IW 0
#define flexjac_flexion_jacobian_SZ_W 0
int flexjac_flexion_jacobian_fixed_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_flexion_jacobian_fixed_port_force_checkout(void);
void flexjac_flexion_jacobian_fixed_port_force_release(int mem);
void flexjac_flexion_jacobian_fixed_port_force_incref(void);
void flexjac_flexion_jacobian_fixed_port_force_decref(void);
casadi_int flexjac_flexion_jacobian_fixed_port_force_n_in(void);
casadi_int flexjac_flexion_jacobian_fixed_port_force_n_out(void);
casadi_real flexjac_flexion_jacobian_fixed_port_force_default_in(casadi_int i);
const char* flexjac_flexion_jacobian_fixed_port_force_name_in(casadi_int i);
const char* flexjac_flexion_jacobian_fixed_port_force_name_out(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_fixed_port_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_fixed_port_force_sparsity_out(casadi_int i);
int flexjac_flexion_jacobian_fixed_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_flexion_jacobian_fixed_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_flexion_jacobian_fixed_port_force_SZ_ARG 5
#define flexjac_flexion_jacobian_fixed_port_force_SZ_RES 1
#define flexjac_flexion_jacobian_fixed_port_force_SZ_IW 0
#define flexjac_flexion_jacobian_fixed_port_force_SZ_W 0
int flexjac_flexion_jacobian_fixed_tip_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_flexion_jacobian_fixed_tip_force_checkout(void);
void flexjac_flexion_jacobian_fixed_tip_force_release(int mem);
void flexjac_flexion_jacobian_fixed_tip_force_incref(void);
void flexjac_flexion_jacobian_fixed_tip_force_decref(void);
casadi_int flexjac_flexion_jacobian_fixed_tip_force_n_in(void);
casadi_int flexjac_flexion_jacobian_fixed_tip_force_n_out(void);
casadi_real flexjac_flexion_jacobian_fixed_tip_force_default_in(casadi_int i);
const char* flexjac_flexion_jacobian_fixed_tip_force_name_in(casadi_int i);
const char* flexjac_flexion_jacobian_fixed_tip_force_name_out(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_fixed_tip_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_flexion_jacobian_fixed_tip_force_sparsity_out(casadi_int i);
int flexjac_flexion_jacobian_fixed_tip_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_flexion_jacobian_fixed_tip_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_flexion_jacobian_fixed_tip_force_SZ_ARG 5
#define flexjac_flexion_jacobian_fixed_tip_force_SZ_RES 1
#define flexjac_flexion_jacobian_fixed_tip_force_SZ_IW 0
#define flexjac_flexion_jacobian_fixed_tip_force_SZ_W 0
int flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_lever_jacobian_checkout(void);
void flexjac_lever_jacobian_release(int mem);
void flexjac_lever_jacobian_incref(void);
void flexjac_lever_jacobian_decref(void);
casadi_int flexjac_lever_jacobian_n_in(void);
casadi_int flexjac_lever_jacobian_n_out(void);
casadi_real flexjac_lever_jacobian_default_in(casadi_int i);
const char* flexjac_lever_jacobian_name_in(casadi_int i);
const char* flexjac_lever_jacobian_name_out(casadi_int i);
const casadi_int* flexjac_lever_jacobian_sparsity_in(casadi_int i);
const casadi_int* flexjac_lever_jacobian_sparsity_out(casadi_int i);
int flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_lever_jacobian_SZ_ARG 3
#define flexjac_lever_jacobian_SZ_RES 1
#define flexjac_lever_jacobian_SZ_IW 0
#define flexjac_lever_jacobian_SZ_W 0
int flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_forward_port_force_checkout(void);
void flexjac_forward_port_force_release(int mem);
void flexjac_forward_port_force_incref(void);
void flexjac_forward_port_force_decref(void);
casadi_int flexjac_forward_port_force_n_in(void);
casadi_int flexjac_forward_port_force_n_out(void);
casadi_real flexjac_forward_port_force_default_in(casadi_int i);
const char* flexjac_forward_port_force_name_in(casadi_int i);
const char* flexjac_forward_port_force_name_out(casadi_int i);
const casadi_int* flexjac_forward_port_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_forward_port_force_sparsity_out(casadi_int i);
int flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_forward_port_force_SZ_ARG 4
#define flexjac_forward_port_force_SZ_RES 1
#define flexjac_forward_port_force_SZ_IW 0
#define flexjac_forward_port_force_SZ_W 0
int flexjac_forward_tip_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_forward_tip_force_checkout(void);
void flexjac_forward_tip_force_release(int mem);
void flexjac_forward_tip_force_incref(void);
void flexjac_forward_tip_force_decref(void);
casadi_int flexjac_forward_tip_force_n_in(void);
casadi_int flexjac_forward_tip_force_n_out(void);
casadi_real flexjac_forward_tip_force_default_in(casadi_int i);
const char* flexjac_forward_tip_force_name_in(casadi_int i);
const char* flexjac_forward_tip_force_name_out(casadi_int i);
const casadi_int* flexjac_forward_tip_force_sparsity_in(casadi_int i);
const casadi_int* flexjac_forward_tip_force_sparsity_out(casadi_int i);
int flexjac_forward_tip_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_forward_tip_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_forward_tip_force_SZ_ARG 4
#define flexjac_forward_tip_force_SZ_RES 1
#define flexjac_forward_tip_force_SZ_IW 0
#define flexjac_forward_tip_force_SZ_W 0
int flexjac_motion_error(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_motion_error_checkout(void);
void flexjac_motion_error_release(int mem);
void flexjac_motion_error_incref(void);
void flexjac_motion_error_decref(void);
casadi_int flexjac_motion_error_n_in(void);
casadi_int flexjac_motion_error_n_out(void);
casadi_real flexjac_motion_error_default_in(casadi_int i);
const char* flexjac_motion_error_name_in(casadi_int i);
const char* flexjac_motion_error_name_out(casadi_int i);
const casadi_int* flexjac_motion_error_sparsity_in(casadi_int i);
const casadi_int* flexjac_motion_error_sparsity_out(casadi_int i);
int flexjac_motion_error_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_motion_error_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_motion_error_SZ_ARG 2
#define flexjac_motion_error_SZ_RES 1
#define flexjac_motion_error_SZ_IW 0
#define flexjac_motion_error_SZ_W 0
int flexjac_beam_shape(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_beam_shape_checkout(void);
void flexjac_beam_shape_release(int mem);
void flexjac_beam_shape_incref(void);
void flexjac_beam_shape_decref(void);
casadi_int flexjac_beam_shape_n_in(void);
casadi_int flexjac_beam_shape_n_out(void);
casadi_real flexjac_beam_shape_default_in(casadi_int i);
const char* flexjac_beam_shape_name_in(casadi_int i);
const char* flexjac_beam_shape_name_out(casadi_int i);
const casadi_int* flexjac_beam_shape_sparsity_in(casadi_int i);
const casadi_int* flexjac_beam_shape_sparsity_out(casadi_int i);
int flexjac_beam_shape_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_beam_shape_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_beam_shape_SZ_ARG 4
#define flexjac_beam_shape_SZ_RES 1
#define flexjac_beam_shape_SZ_IW 0
#define flexjac_beam_shape_SZ_W 0
int flexjac_predict_pinned(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_predict_pinned_checkout(void);
void flexjac_predict_pinned_release(int mem);
void flexjac_predict_pinned_incref(void);
void flexjac_predict_pinned_decref(void);
casadi_int flexjac_predict_pinned_n_in(void);
casadi_int flexjac_predict_pinned_n_out(void);
casadi_real flexjac_predict_pinned_default_in(casadi_int i);
const char* flexjac_predict_pinned_name_in(casadi_int i);
const char* flexjac_predict_pinned_name_out(casadi_int i);
const casadi_int* flexjac_predict_pinned_sparsity_in(casadi_int i);
const casadi_int* flexjac_predict_pinned_sparsity_out(casadi_int i);
int flexjac_predict_pinned_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_predict_pinned_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_predict_pinned_SZ_ARG 6
#define flexjac_predict_pinned_SZ_RES 1
#define flexjac_predict_pinned_SZ_IW 0
#define flexjac_predict_pinned_SZ_W 0
int flexjac_predict_clamped(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_predict_clamped_checkout(void);
void flexjac_predict_clamped_release(int mem);
void flexjac_predict_clamped_incref(void);
void flexjac_predict_clamped_decref(void);
casadi_int flexjac_predict_clamped_n_in(void);
casadi_int flexjac_predict_clamped_n_out(void);
casadi_real flexjac_predict_clamped_default_in(casadi_int i);
const char* flexjac_predict_clamped_name_in(casadi_int i);
const char* flexjac_predict_clamped_name_out(casadi_int i);
const casadi_int* flexjac_predict_clamped_sparsity_in(casadi_int i);
const casadi_int* flexjac_predict_clamped_sparsity_out(casadi_int i);
int flexjac_predict_clamped_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_predict_clamped_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_predict_clamped_SZ_ARG 6
#define flexjac_predict_clamped_SZ_RES 1
#define flexjac_predict_clamped_SZ_IW 0
#define flexjac_predict_clamped_SZ_W 0
int flexjac_appendix_corrected(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int flexjac_appendix_corrected_checkout(void);
void flexjac_appendix_corrected_release(int mem);
void flexjac_appendix_corrected_incref(void);
void flexjac_appendix_corrected_decref(void);
casadi_int flexjac_appendix_corrected_n_in(void);
casadi_int flexjac_appendix_corrected_n_out(void);
casadi_real flexjac_appendix_corrected_default_in(casadi_int i);
const char* flexjac_appendix_corrected_name_in(casadi_int i);
const char* flexjac_appendix_corrected_name_out(casadi_int i);
const casadi_int* flexjac_appendix_corrected_sparsity_in(casadi_int i);
const casadi_int* flexjac_appendix_corrected_sparsity_out(casadi_int i);
int flexjac_appendix_corrected_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int flexjac_appendix_corrected_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define flexjac_appendix_corrected_SZ_ARG 5
#define flexjac_appendix_corrected_SZ_RES 1
#define flexjac_appendix_corrected_SZ_IW 0
#define flexjac_appendix_corrected_SZ_W 0
int fwd1_flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int fwd1_flexjac_estimate_checkout(void);
void fwd1_flexjac_estimate_release(int mem);
void fwd1_flexjac_estimate_incref(void);
void fwd1_flexjac_estimate_decref(void);
casadi_int fwd1_flexjac_estimate_n_in(void);
casadi_int fwd1_flexjac_estimate_n_out(void);
casadi_real fwd1_flexjac_estimate_default_in(casadi_int i);
const char* fwd1_flexjac_estimate_name_in(casadi_int i);
const char* fwd1_flexjac_estimate_name_out(casadi_int i);
const casadi_int* fwd1_flexjac_estimate_sparsity_in(casadi_int i);
const casadi_int* fwd1_flexjac_estimate_sparsity_out(casadi_int i);
int fwd1_flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int fwd1_flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define fwd1_flexjac_estimate_SZ_ARG 7
#define fwd1_flexjac_estimate_SZ_RES 1
#define fwd1_flexjac_estimate_SZ_IW 0
#define fwd1_flexjac_estimate_SZ_W 0
int adj1_flexjac_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int adj1_flexjac_estimate_checkout(void);
void adj1_flexjac_estimate_release(int mem);
void adj1_flexjac_estimate_incref(void);
void adj1_flexjac_estimate_decref(void);
casadi_int adj1_flexjac_estimate_n_in(void);
casadi_int adj1_flexjac_estimate_n_out(void);
casadi_real adj1_flexjac_estimate_default_in(casadi_int i);
const char* adj1_flexjac_estimate_name_in(casadi_int i);
const char* adj1_flexjac_estimate_name_out(casadi_int i);
const casadi_int* adj1_flexjac_estimate_sparsity_in(casadi_int i);
const casadi_int* adj1_flexjac_estimate_sparsity_out(casadi_int i);
int adj1_flexjac_estimate_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int adj1_flexjac_estimate_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define adj1_flexjac_estimate_SZ_ARG 5
#define adj1_flexjac_estimate_SZ_RES 3
#define adj1_flexjac_estimate_SZ_IW 0
#define adj1_flexjac_estimate_SZ_W 0
int fwd1_flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int fwd1_flexjac_flexion_jacobian_checkout(void);
void fwd1_flexjac_flexion_jacobian_release(int mem);
void fwd1_flexjac_flexion_jacobian_incref(void);
void fwd1_flexjac_flexion_jacobian_decref(void);
casadi_int fwd1_flexjac_flexion_jacobian_n_in(void);
casadi_int fwd1_flexjac_flexion_jacobian_n_out(void);
casadi_real fwd1_flexjac_flexion_jacobian_default_in(casadi_int i);
const char* fwd1_flexjac_flexion_jacobian_name_in(casadi_int i);
const char* fwd1_flexjac_flexion_jacobian_name_out(casadi_int i);
const casadi_int* fwd1_flexjac_flexion_jacobian_sparsity_in(casadi_int i);
const casadi_int* fwd1_flexjac_flexion_jacobian_sparsity_out(casadi_int i);
int fwd1_flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int fwd1_flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define fwd1_flexjac_flexion_jacobian_SZ_ARG 7
#define fwd1_flexjac_flexion_jacobian_SZ_RES 1
#define fwd1_flexjac_flexion_jacobian_SZ_IW 0
#define fwd1_flexjac_flexion_jacobian_SZ_W 0
int adj1_flexjac_flexion_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int adj1_flexjac_flexion_jacobian_checkout(void);
void adj1_flexjac_flexion_jacobian_release(int mem);
void adj1_flexjac_flexion_jacobian_incref(void);
void adj1_flexjac_flexion_jacobian_decref(void);
casadi_int adj1_flexjac_flexion_jacobian_n_in(void);
casadi_int adj1_flexjac_flexion_jacobian_n_out(void);
casadi_real adj1_flexjac_flexion_jacobian_default_in(casadi_int i);
const char* adj1_flexjac_flexion_jacobian_name_in(casadi_int i);
const char* adj1_flexjac_flexion_jacobian_name_out(casadi_int i);
const casadi_int* adj1_flexjac_flexion_jacobian_sparsity_in(casadi_int i);
const casadi_int* adj1_flexjac_flexion_jacobian_sparsity_out(casadi_int i);
int adj1_flexjac_flexion_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int adj1_flexjac_flexion_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define adj1_flexjac_flexion_jacobian_SZ_ARG 5
#define adj1_flexjac_flexion_jacobian_SZ_RES 3
#define adj1_flexjac_flexion_jacobian_SZ_IW 0
#define adj1_flexjac_flexion_jacobian_SZ_W 0
int fwd1_flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int fwd1_flexjac_lever_jacobian_checkout(void);
void fwd1_flexjac_lever_jacobian_release(int mem);
void fwd1_flexjac_lever_jacobian_incref(void);
void fwd1_flexjac_lever_jacobian_decref(void);
casadi_int fwd1_flexjac_lever_jacobian_n_in(void);
casadi_int fwd1_flexjac_lever_jacobian_n_out(void);
casadi_real fwd1_flexjac_lever_jacobian_default_in(casadi_int i);
const char* fwd1_flexjac_lever_jacobian_name_in(casadi_int i);
const char* fwd1_flexjac_lever_jacobian_name_out(casadi_int i);
const casadi_int* fwd1_flexjac_lever_jacobian_sparsity_in(casadi_int i);
const casadi_int* fwd1_flexjac_lever_jacobian_sparsity_out(casadi_int i);
int fwd1_flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int fwd1_flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define fwd1_flexjac_lever_jacobian_SZ_ARG 7
#define fwd1_flexjac_lever_jacobian_SZ_RES 1
#define fwd1_flexjac_lever_jacobian_SZ_IW 0
#define fwd1_flexjac_lever_jacobian_SZ_W 0
int adj1_flexjac_lever_jacobian(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int adj1_flexjac_lever_jacobian_checkout(void);
void adj1_flexjac_lever_jacobian_release(int mem);
void adj1_flexjac_lever_jacobian_incref(void);
void adj1_flexjac_lever_jacobian_decref(void);
casadi_int adj1_flexjac_lever_jacobian_n_in(void);
casadi_int adj1_flexjac_lever_jacobian_n_out(void);
casadi_real adj1_flexjac_lever_jacobian_default_in(casadi_int i);
const char* adj1_flexjac_lever_jacobian_name_in(casadi_int i);
const char* adj1_flexjac_lever_jacobian_name_out(casadi_int i);
const casadi_int* adj1_flexjac_lever_jacobian_sparsity_in(casadi_int i);
const casadi_int* adj1_flexjac_lever_jacobian_sparsity_out(casadi_int i);
int adj1_flexjac_lever_jacobian_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int adj1_flexjac_lever_jacobian_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define adj1_flexjac_lever_jacobian_SZ_ARG 5
#define adj1_flexjac_lever_jacobian_SZ_RES 3
#define adj1_flexjac_lever_jacobian_SZ_IW 0
#define adj1_flexjac_lever_jacobian_SZ_W 0
int fwd1_flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int fwd1_flexjac_forward_port_force_checkout(void);
void fwd1_flexjac_forward_port_force_release(int mem);
void fwd1_flexjac_forward_port_force_incref(void);
void fwd1_flexjac_forward_port_force_decref(void);
casadi_int fwd1_flexjac_forward_port_force_n_in(void);
casadi_int fwd1_flexjac_forward_port_force_n_out(void);
casadi_real fwd1_flexjac_forward_port_force_default_in(casadi_int i);
const char* fwd1_flexjac_forward_port_force_name_in(casadi_int i);
const char* fwd1_flexjac_forward_port_force_name_out(casadi_int i);
const casadi_int* fwd1_flexjac_forward_port_force_sparsity_in(casadi_int i);
const casadi_int* fwd1_flexjac_forward_port_force_sparsity_out(casadi_int i);
int fwd1_flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int fwd1_flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define fwd1_flexjac_forward_port_force_SZ_ARG 9
#define fwd1_flexjac_forward_port_force_SZ_RES 1
#define fwd1_flexjac_forward_port_force_SZ_IW 0
#define fwd1_flexjac_forward_port_force_SZ_W 0
int adj1_flexjac_forward_port_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int adj1_flexjac_forward_port_force_checkout(void);
void adj1_flexjac_forward_port_force_release(int mem);
void adj1_flexjac_forward_port_force_incref(void);
void adj1_flexjac_forward_port_force_decref(void);
casadi_int adj1_flexjac_forward_port_force_n_in(void);
casadi_int adj1_flexjac_forward_port_force_n_out(void);
casadi_real adj1_flexjac_forward_port_force_default_in(casadi_int i);
const char* adj1_flexjac_forward_port_force_name_in(casadi_int i);
const char* adj1_flexjac_forward_port_force_name_out(casadi_int i);
const casadi_int* adj1_flexjac_forward_port_force_sparsity_in(casadi_int i);
const casadi_int* adj1_flexjac_forward_port_force_sparsity_out(casadi_int i);
int adj1_flexjac_forward_port_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int adj1_flexjac_forward_port_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w);
#define adj1_flexjac_forward_port_force_SZ_ARG 6
#define adj1_flexjac_forward_port_force_SZ_RES 4
#define adj1_flexjac_forward_port_force_SZ_IW 0
#define adj1_flexjac_forward_port_force_SZ_W 0
void flexjac__casadi_version(int* major, int* minor, int* patch);
int flexjac__casadi_int_size(void);
int flexjac__casadi_real_size(void);
/* Every function of this file, for X-macro tables. */
#ifndef FLEXJAC_H_INCLUDED
#define FLEXJAC_H_INCLUDED
#define flexjac_FUNCTION_LIST(X) X(flexjac_estimate) X(flexjac_flexion_jacobian) X(flexjac_flexion_jacobian_fixed_port_force) X(flexjac_flexion_jacobian_fixed_tip_force) X(flexjac_lever_jacobian) X(flexjac_forward_port_force) X(flexjac_forward_tip_force) X(flexjac_motion_error) X(flexjac_beam_shape) X(flexjac_predict_pinned) X(flexjac_predict_clamped) X(flexjac_appendix_corrected)
#ifdef __cplusplus
} /* extern "C" */
#endif
#endif /* FLEXJAC_H_INCLUDED */
