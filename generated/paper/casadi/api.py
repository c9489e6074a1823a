"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the
installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each calls its flat function (and, deciding a path, the flat function and the lever again)
through the stages below, which hold only what the named function adds (shapes, names, the
path code and its branches).

Functions (operations = CasADi instructions):
  flexjac_api_estimate_outputs                           63 operations
  flexjac_api_flexion_jacobian_choose                    200 operations
  flexjac_api_flexion_jacobian_outputs                   63 operations
  flexjac_api_flexion_jacobian_fixed_port_force_outputs  8 operations
  flexjac_api_flexion_jacobian_fixed_tip_force_outputs   8 operations
  flexjac_api_lever_jacobian_outputs                     8 operations
  flexjac_api_forward_port_force_outputs                 12 operations
  flexjac_api_forward_tip_force_outputs                  12 operations
  flexjac_api_motion_error_outputs                       4 operations
  flexjac_api_beam_shape_outputs                         4 operations
  flexjac_api_predict_pinned_outputs                     14 operations
  flexjac_api_predict_clamped_outputs                    14 operations
"""

# ruff: noqa

NAMES = (
    'flexjac_api_estimate_outputs',
    'flexjac_api_flexion_jacobian_choose',
    'flexjac_api_flexion_jacobian_outputs',
    'flexjac_api_flexion_jacobian_fixed_port_force_outputs',
    'flexjac_api_flexion_jacobian_fixed_tip_force_outputs',
    'flexjac_api_lever_jacobian_outputs',
    'flexjac_api_forward_port_force_outputs',
    'flexjac_api_forward_tip_force_outputs',
    'flexjac_api_motion_error_outputs',
    'flexjac_api_beam_shape_outputs',
    'flexjac_api_predict_pinned_outputs',
    'flexjac_api_predict_clamped_outputs',
)


def _build_flexjac_api_estimate_outputs():
    """flexjac_api_estimate_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 7, 1)
    v0 = i4[0]
    v2 = i4[1]
    v4 = i4[2]
    v6 = i4[3]
    v8 = i4[4]
    v10 = i4[5]
    v12 = i4[6]
    v14 = ca.SX(0.0)
    v15 = i2[0]
    v16 = v14 < v15
    v17 = ca.fabs(v15)
    v18 = ca.SX(float("inf"))
    v19 = v17 < v18
    v20 = ca.SX(1.0)
    v21 = v19 == v20
    v22 = ca.logic_and(v16, v21)
    v23 = ca.logic_not(v22)
    v24 = ca.SX(-2.0)
    v25 = ca.if_else(v23, v24, 0)
    v26 = v25 != v14
    v27 = ca.if_else(v26, v25, 0)
    v28 = ca.logic_not(v26)
    v29 = ca.fabs(v12)
    v30 = v29 < v18
    v31 = v30 == v20
    v32 = ca.logic_and(v20, v31)
    v33 = i3[0]
    v34 = ca.fabs(v12)
    v35 = v33 < v34
    v36 = ca.logic_and(v32, v35)
    v37 = ca.logic_not(v36)
    v38 = ca.if_else(v37, v20, 0)
    v39 = ca.fabs(v0)
    v40 = v39 < v18
    v41 = v40 == v20
    v42 = ca.logic_and(v20, v41)
    v43 = v0 * v34
    v44 = v14 < v43
    v45 = ca.logic_and(v42, v44)
    v46 = v15 - v0
    v47 = v46 * v34
    v48 = v14 < v47
    v49 = ca.logic_and(v45, v48)
    v50 = ca.logic_not(v49)
    v51 = ca.SX(2.0)
    v52 = ca.if_else(v50, v51, 0)
    v53 = ca.if_else(v36, v52, 0)
    v54 = v38 + v53
    v55 = v54 == v14
    v56 = ca.logic_not(v55)
    v57 = ca.SX(3.0)
    v58 = v57 + v54
    v59 = ca.if_else(v56, v58, 0)
    v60 = ca.if_else(v28, v59, 0)
    v61 = v27 + v60
    return ca.Function('flexjac_api_estimate_outputs', [i0, i1, i2, i3, i4], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_api_flexion_jacobian_choose():
    """flexjac_api_flexion_jacobian_choose: 200 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 11, 1)
    v0 = ca.SX(0.0)
    v1 = i2[0]
    v2 = v0 < v1
    v3 = ca.fabs(v1)
    v4 = ca.SX(float("inf"))
    v5 = v3 < v4
    v6 = ca.SX(1.0)
    v7 = v5 == v6
    v8 = ca.logic_and(v2, v7)
    v9 = ca.logic_not(v8)
    v10 = ca.SX(-2.0)
    v11 = ca.if_else(v9, v10, 0)
    v12 = v11 != v0
    v13 = ca.if_else(v12, v11, 0)
    v14 = ca.logic_not(v12)
    v15 = i5[10]
    v16 = ca.fabs(v15)
    v17 = v16 < v4
    v18 = v17 == v6
    v19 = ca.logic_and(v6, v18)
    v20 = i4[0]
    v21 = ca.fabs(v15)
    v22 = v20 < v21
    v23 = ca.logic_and(v19, v22)
    v24 = ca.logic_not(v23)
    v25 = ca.if_else(v24, v6, 0)
    v26 = i5[4]
    v27 = ca.fabs(v26)
    v28 = v27 < v4
    v29 = v28 == v6
    v30 = ca.logic_and(v6, v29)
    v31 = v26 * v21
    v32 = v0 < v31
    v33 = ca.logic_and(v30, v32)
    v34 = v1 - v26
    v35 = v34 * v21
    v36 = v0 < v35
    v37 = ca.logic_and(v33, v36)
    v38 = ca.logic_not(v37)
    v39 = ca.SX(2.0)
    v40 = ca.if_else(v38, v39, 0)
    v41 = i5[0]
    v42 = ca.fabs(v41)
    v43 = v42 < v4
    v44 = ca.logic_and(v6, v43)
    v45 = i5[1]
    v46 = ca.fabs(v45)
    v47 = v46 < v4
    v48 = ca.logic_and(v44, v47)
    v49 = i5[2]
    v50 = ca.fabs(v49)
    v51 = v50 < v4
    v52 = ca.logic_and(v48, v51)
    v53 = i5[3]
    v54 = ca.fabs(v53)
    v55 = v54 < v4
    v56 = ca.logic_and(v52, v55)
    v57 = v56 != v6
    v58 = ca.SX(3.0)
    v59 = ca.if_else(v57, v58, 0)
    v60 = ca.if_else(v37, v59, 0)
    v61 = v40 + v60
    v62 = ca.if_else(v23, v61, 0)
    v63 = v25 + v62
    v64 = v63 == v0
    v65 = ca.logic_not(v64)
    v66 = i3[0]
    v67 = ca.fabs(v66)
    v68 = v67 < v4
    v69 = ca.logic_and(v6, v68)
    v70 = i3[1]
    v71 = ca.fabs(v70)
    v72 = v71 < v4
    v73 = ca.logic_and(v69, v72)
    v74 = v73 == v0
    v75 = v58 + v63
    v76 = ca.if_else(v74, v75, 0)
    v77 = ca.logic_not(v74)
    v78 = i0[0]
    v79 = v66 - v78
    v80 = v79 * v79
    v81 = i0[1]
    v82 = v70 - v81
    v83 = v82 * v82
    v84 = v80 + v83
    v85 = ca.sqrt(v84)
    v86 = ca.SX(1e-12)
    v87 = v86 * v1
    v88 = v85 <= v87
    v89 = v88 == v6
    v90 = ca.SX(7.0)
    v91 = ca.if_else(v89, v90, 0)
    v92 = ca.logic_not(v89)
    v93 = v66 - v78
    v94 = v93 * v93
    v95 = v70 - v81
    v96 = v95 * v95
    v97 = v94 + v96
    v98 = ca.sqrt(v97)
    v99 = v1 / v98
    v100 = v6 - v99
    v101 = v1 * v94
    v102 = ca.SX(-1.5)
    v103 = ca.constpow(v97, v102)
    v104 = v101 * v103
    v105 = v100 + v104
    v106 = ca.fabs(v105)
    v107 = v106 < v4
    v108 = ca.logic_and(v6, v107)
    v109 = v1 * v103
    v110 = v109 * v93
    v111 = v110 * v95
    v112 = ca.fabs(v111)
    v113 = v112 < v4
    v114 = ca.logic_and(v108, v113)
    v115 = ca.fabs(v111)
    v116 = v115 < v4
    v117 = ca.logic_and(v114, v116)
    v118 = v6 - v99
    v119 = v1 * v96
    v120 = v119 * v103
    v121 = v118 + v120
    v122 = ca.fabs(v121)
    v123 = v122 < v4
    v124 = ca.logic_and(v117, v123)
    v125 = v124 == v0
    v126 = ca.SX(9.0)
    v127 = ca.if_else(v125, v126, 0)
    v128 = ca.logic_not(v125)
    v129 = ca.if_else(v128, v63, 0)
    v130 = v127 + v129
    v131 = ca.if_else(v92, v130, 0)
    v132 = v91 + v131
    v133 = ca.if_else(v77, v132, 0)
    v134 = v76 + v133
    v135 = ca.if_else(v65, v134, 0)
    v136 = ca.if_else(v14, v135, 0)
    v137 = v13 + v136
    v139 = v137 == v0
    v141 = v6 <= v137
    v142 = v137 <= v58
    v143 = ca.logic_and(v141, v142)
    v145 = ca.if_else(v139, v78, 0)
    v146 = ca.logic_not(v139)
    v147 = ca.SX(-0.25)
    v148 = ca.if_else(v146, v147, 0)
    v149 = v145 + v148
    v151 = ca.if_else(v139, v81, 0)
    v153 = i0[2]
    v154 = ca.if_else(v139, v153, 0)
    v155 = ca.SX(-0.0131)
    v156 = ca.if_else(v146, v155, 0)
    v157 = v154 + v156
    v159 = i1[0]
    v160 = ca.if_else(v139, v159, 0)
    v161 = ca.logic_not(v139)
    v162 = ca.SX(0.105)
    v163 = ca.if_else(v161, v162, 0)
    v164 = v160 + v163
    v166 = i1[1]
    v167 = ca.if_else(v139, v166, 0)
    v168 = ca.SX(0.0039)
    v169 = ca.if_else(v161, v168, 0)
    v170 = v167 + v169
    v172 = i1[2]
    v173 = ca.if_else(v139, v172, 0)
    v174 = ca.SX(0.0428)
    v175 = ca.if_else(v161, v174, 0)
    v176 = v173 + v175
    v178 = ca.if_else(v139, v1, 0)
    v179 = ca.logic_not(v139)
    v180 = ca.SX(0.355)
    v181 = ca.if_else(v179, v180, 0)
    v182 = v178 + v181
    v184 = ca.if_else(v143, v78, 0)
    v185 = ca.logic_not(v143)
    v186 = ca.if_else(v185, v147, 0)
    v187 = v184 + v186
    v189 = ca.if_else(v143, v81, 0)
    v191 = ca.if_else(v143, v66, 0)
    v193 = ca.if_else(v143, v70, 0)
    v195 = ca.if_else(v143, v1, 0)
    v196 = ca.logic_not(v143)
    v197 = ca.if_else(v196, v180, 0)
    v198 = v195 + v197
    return ca.Function('flexjac_api_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v137), ca.vertcat(v139), ca.vertcat(v143), ca.vertcat(v149, v151, v157), ca.vertcat(v164, v170, v176), ca.vertcat(v182), ca.vertcat(v187, v189), ca.vertcat(v191, v193), ca.vertcat(v198)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8'])


def _build_flexjac_api_flexion_jacobian_outputs():
    """flexjac_api_flexion_jacobian_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 11, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 1, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 11, 1)
    i10 = ca.SX.sym('i10', 4, 1)
    v0 = i7[0]
    v1 = i9[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = i8[0]
    v5 = i10[0]
    v6 = ca.if_else(v4, v5, 0)
    v7 = ca.logic_not(v4)
    v8 = ca.SX(float("nan"))
    v9 = ca.if_else(v7, v8, 0)
    v10 = v6 + v9
    v11 = ca.if_else(v3, v10, 0)
    v12 = v2 + v11
    v14 = i9[2]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i10[2]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i9[1]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i10[1]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i9[3]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i10[3]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i5[4]
    v49 = i5[5]
    v51 = i5[6]
    v53 = i5[7]
    v55 = i5[8]
    v57 = i5[9]
    v59 = i5[10]
    v61 = i6[0]
    return ca.Function('flexjac_api_flexion_jacobian_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10], [ca.reshape(ca.vertcat(v12, v23, v34, v45), 2, 2), ca.vertcat(v47), ca.vertcat(v49), ca.vertcat(v51), ca.vertcat(v53, v55), ca.vertcat(v57), ca.vertcat(v59), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7'])


def _build_flexjac_api_flexion_jacobian_fixed_port_force_outputs():
    """flexjac_api_flexion_jacobian_fixed_port_force_outputs: 8 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 4, 1)
    v0 = i5[0]
    v2 = i5[2]
    v4 = i5[1]
    v6 = i5[3]
    return ca.Function('flexjac_api_flexion_jacobian_fixed_port_force_outputs', [i0, i1, i2, i3, i4, i5], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0'])


def _build_flexjac_api_flexion_jacobian_fixed_tip_force_outputs():
    """flexjac_api_flexion_jacobian_fixed_tip_force_outputs: 8 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 4, 1)
    v0 = i5[0]
    v2 = i5[2]
    v4 = i5[1]
    v6 = i5[3]
    return ca.Function('flexjac_api_flexion_jacobian_fixed_tip_force_outputs', [i0, i1, i2, i3, i4, i5], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0'])


def _build_flexjac_api_lever_jacobian_outputs():
    """flexjac_api_lever_jacobian_outputs: 8 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 4, 1)
    v0 = i3[0]
    v2 = i3[2]
    v4 = i3[1]
    v6 = i3[3]
    return ca.Function('flexjac_api_lever_jacobian_outputs', [i0, i1, i2, i3], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2)], ['i0', 'i1', 'i2', 'i3'], ['o0'])


def _build_flexjac_api_forward_port_force_outputs():
    """flexjac_api_forward_port_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    v0 = i4[0]
    v2 = i4[1]
    v4 = i4[2]
    v6 = i4[3]
    v8 = i4[4]
    v10 = i4[5]
    return ca.Function('flexjac_api_forward_port_force_outputs', [i0, i1, i2, i3, i4], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_api_forward_tip_force_outputs():
    """flexjac_api_forward_tip_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    v0 = i4[0]
    v2 = i4[1]
    v4 = i4[2]
    v6 = i4[3]
    v8 = i4[4]
    v10 = i4[5]
    return ca.Function('flexjac_api_forward_tip_force_outputs', [i0, i1, i2, i3, i4], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_api_motion_error_outputs():
    """flexjac_api_motion_error_outputs: 4 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 2)
    i1 = ca.SX.sym('i1', 2, 2)
    i2 = ca.SX.sym('i2', 2, 1)
    v0 = i2[0]
    v2 = i2[1]
    return ca.Function('flexjac_api_motion_error_outputs', [i0, i1, i2], [ca.vertcat(v0), ca.vertcat(v2)], ['i0', 'i1', 'i2'], ['o0', 'o1'])


def _build_flexjac_api_beam_shape_outputs():
    """flexjac_api_beam_shape_outputs: 4 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 1, 1)
    i1 = ca.SX.sym('i1', 1, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 2, 1)
    v0 = i4[0]
    v2 = i4[1]
    return ca.Function('flexjac_api_beam_shape_outputs', [i0, i1, i2, i3, i4], [ca.vertcat(v0), ca.vertcat(v2)], ['i0', 'i1', 'i2', 'i3', 'i4'], ['o0', 'o1'])


def _build_flexjac_api_predict_pinned_outputs():
    """flexjac_api_predict_pinned_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 4, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_api_predict_pinned_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_api_predict_clamped_outputs():
    """flexjac_api_predict_clamped_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 4, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_api_predict_clamped_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


_BUILDERS = {
    'flexjac_api_estimate_outputs': _build_flexjac_api_estimate_outputs,
    'flexjac_api_flexion_jacobian_choose': _build_flexjac_api_flexion_jacobian_choose,
    'flexjac_api_flexion_jacobian_outputs': _build_flexjac_api_flexion_jacobian_outputs,
    'flexjac_api_flexion_jacobian_fixed_port_force_outputs': _build_flexjac_api_flexion_jacobian_fixed_port_force_outputs,
    'flexjac_api_flexion_jacobian_fixed_tip_force_outputs': _build_flexjac_api_flexion_jacobian_fixed_tip_force_outputs,
    'flexjac_api_lever_jacobian_outputs': _build_flexjac_api_lever_jacobian_outputs,
    'flexjac_api_forward_port_force_outputs': _build_flexjac_api_forward_port_force_outputs,
    'flexjac_api_forward_tip_force_outputs': _build_flexjac_api_forward_tip_force_outputs,
    'flexjac_api_motion_error_outputs': _build_flexjac_api_motion_error_outputs,
    'flexjac_api_beam_shape_outputs': _build_flexjac_api_beam_shape_outputs,
    'flexjac_api_predict_pinned_outputs': _build_flexjac_api_predict_pinned_outputs,
    'flexjac_api_predict_clamped_outputs': _build_flexjac_api_predict_clamped_outputs,
}


def _stage(name):
    """The casadi.Function called name, rebuilt on the installed CasADi."""
    try:
        builder = _BUILDERS[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {NAMES}") from None
    return builder()


# The named functions, composed as derive/planar/casadi_api.py composes them: the flat
# function of functions.py (beside this file), the stages above, and for a function that
# decides a path the flat function and the lever again on the inputs the first stage chose.
RECIPES = {  # symbol: (flat, lever, inputs (name, rows, cols), flat inputs, output names)
    'flexjac_api_estimate': ('flexjac_estimate', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('bending_tol', 1, 1)], 3, ('port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_api_flexion_jacobian': ('flexjac_flexion_jacobian', 'flexjac_lever_jacobian', [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('port_hint', 2, 1), ('bending_tol', 1, 1)], 3, ('J', 'port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_api_flexion_jacobian_fixed_port_force': ('flexjac_flexion_jacobian_fixed_port_force', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('port_arc_length', 1, 1), ('force_over_ei', 1, 1), ('length', 1, 1)], 5, ('J',)),
    'flexjac_api_flexion_jacobian_fixed_tip_force': ('flexjac_flexion_jacobian_fixed_tip_force', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('port_arc_length', 1, 1), ('force_over_ei', 1, 1), ('length', 1, 1)], 5, ('J',)),
    'flexjac_api_lever_jacobian': ('flexjac_lever_jacobian', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('length', 1, 1)], 3, ('J',)),
    'flexjac_api_forward_port_force': ('flexjac_forward_port_force', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1)], 4, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_api_forward_tip_force': ('flexjac_forward_tip_force', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1)], 4, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_api_motion_error': ('flexjac_motion_error', None, [('j_true', 2, 2), ('j_est', 2, 2)], 2, ('motion_error', 'det_j_est')),
    'flexjac_api_beam_shape': ('flexjac_beam_shape', None, [('x_m', 1, 1), ('port_arc_length', 1, 1), ('port_force_over_ei', 1, 1), ('length', 1, 1)], 4, ('deflection', 'slope')),
    'flexjac_api_predict_pinned': ('flexjac_predict_pinned', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('ei', 1, 1), ('length', 1, 1), ('params', 4, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
    'flexjac_api_predict_clamped': ('flexjac_predict_clamped', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('ei', 1, 1), ('length', 1, 1), ('params', 4, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
}
_FLAT = []


def _flat(symbol):
    """A function of functions.py, rebuilt on the installed CasADi."""
    if not _FLAT:
        import importlib.util
        from pathlib import Path

        path = Path(__file__).with_name("functions.py")
        spec = importlib.util.spec_from_file_location(f"{__name__}_functions", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        _FLAT.append(module)
    return _FLAT[0].build(symbol)


def _flatten(m):
    """A named input as the flat function takes it (2x2 matrices row-major)."""
    return m[0, 0], m[0, 1], m[1, 0], m[1, 1]


def build(name):
    """The casadi.Function called name (a named function), rebuilt on the installed CasADi."""
    import casadi as ca

    try:
        flat, lever, inputs, n_flat, names_out = RECIPES[name]
    except KeyError:
        raise KeyError(f"no function {name!r} here; known: {sorted(RECIPES)}") from None
    ins = [ca.SX.sym(n, rows, cols) for n, rows, cols in inputs]
    f = _flat(flat)
    raw = f(*[ca.vertcat(*_flatten(m)) if m.size2() == 2 else m for m in ins[:n_flat]])
    args = [*ins, raw]
    if lever is not None:
        chosen = _stage(name + "_choose")(*args)
        args += [*chosen[:3], f(*chosen[3:3 + n_flat]), _flat(lever)(*chosen[3 + n_flat:])]
    outs = _stage(name + "_outputs")(*args)
    outs = outs if isinstance(outs, (list, tuple)) else [outs]
    return ca.Function(name, ins, list(outs), [n for n, _, _ in inputs], list(names_out))
