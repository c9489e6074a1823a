"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the
installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each calls its flat function (and, deciding a path, the flat function and the lever again)
through the stages below, which hold only what the named function adds (shapes, names, the
path code and its branches).

Functions (operations = CasADi instructions):
  flexjac_catalogue_api_pinned_estimate_outputs             50 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_choose      201 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_outputs     63 operations
  flexjac_catalogue_api_pinned_forward_port_force_outputs   12 operations
  flexjac_catalogue_api_pinned_predict_outputs              14 operations
  flexjac_catalogue_api_clamped_estimate_outputs            49 operations
  flexjac_catalogue_api_clamped_flexion_jacobian_choose     188 operations
  flexjac_catalogue_api_clamped_flexion_jacobian_outputs    63 operations
  flexjac_catalogue_api_clamped_forward_port_force_outputs  12 operations
  flexjac_catalogue_api_clamped_predict_outputs             14 operations
  flexjac_catalogue_api_lever_jacobian_outputs              8 operations
  flexjac_catalogue_api_motion_error_outputs                4 operations
"""

# ruff: noqa

NAMES = (
    'flexjac_catalogue_api_pinned_estimate_outputs',
    'flexjac_catalogue_api_pinned_flexion_jacobian_choose',
    'flexjac_catalogue_api_pinned_flexion_jacobian_outputs',
    'flexjac_catalogue_api_pinned_forward_port_force_outputs',
    'flexjac_catalogue_api_pinned_predict_outputs',
    'flexjac_catalogue_api_clamped_estimate_outputs',
    'flexjac_catalogue_api_clamped_flexion_jacobian_choose',
    'flexjac_catalogue_api_clamped_flexion_jacobian_outputs',
    'flexjac_catalogue_api_clamped_forward_port_force_outputs',
    'flexjac_catalogue_api_clamped_predict_outputs',
    'flexjac_catalogue_api_lever_jacobian_outputs',
    'flexjac_catalogue_api_motion_error_outputs',
)


def _build_flexjac_catalogue_api_pinned_estimate_outputs():
    """flexjac_catalogue_api_pinned_estimate_outputs: 50 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = ca.SX(1.0)
    v15 = ca.fabs(v12)
    v16 = ca.SX(float("inf"))
    v17 = v15 < v16
    v18 = v17 == v14
    v19 = ca.logic_and(v14, v18)
    v20 = i5[0]
    v21 = ca.fabs(v12)
    v22 = v20 < v21
    v23 = ca.logic_and(v19, v22)
    v24 = ca.logic_not(v23)
    v25 = ca.if_else(v24, v14, 0)
    v26 = ca.fabs(v0)
    v27 = v26 < v16
    v28 = v27 == v14
    v29 = ca.logic_and(v14, v28)
    v30 = ca.SX(0.0)
    v31 = v0 * v21
    v32 = v30 < v31
    v33 = ca.logic_and(v29, v32)
    v34 = i2[0]
    v35 = v34 - v0
    v36 = v35 * v21
    v37 = v30 < v36
    v38 = ca.logic_and(v33, v37)
    v39 = ca.logic_not(v38)
    v40 = ca.SX(2.0)
    v41 = ca.if_else(v39, v40, 0)
    v42 = ca.if_else(v23, v41, 0)
    v43 = v25 + v42
    v44 = v43 == v30
    v45 = ca.logic_not(v44)
    v46 = ca.SX(3.0)
    v47 = v46 + v43
    v48 = ca.if_else(v45, v47, 0)
    return ca.Function('flexjac_catalogue_api_pinned_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v48)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_pinned_flexion_jacobian_choose():
    """flexjac_catalogue_api_pinned_flexion_jacobian_choose: 201 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 2, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 11, 1)
    v0 = ca.SX(1.0)
    v1 = i7[10]
    v2 = ca.fabs(v1)
    v3 = ca.SX(float("inf"))
    v4 = v2 < v3
    v5 = v4 == v0
    v6 = ca.logic_and(v0, v5)
    v7 = i6[0]
    v8 = ca.fabs(v1)
    v9 = v7 < v8
    v10 = ca.logic_and(v6, v9)
    v11 = ca.logic_not(v10)
    v12 = ca.if_else(v11, v0, 0)
    v13 = i7[4]
    v14 = ca.fabs(v13)
    v15 = v14 < v3
    v16 = v15 == v0
    v17 = ca.logic_and(v0, v16)
    v18 = ca.SX(0.0)
    v19 = v13 * v8
    v20 = v18 < v19
    v21 = ca.logic_and(v17, v20)
    v22 = i2[0]
    v23 = v22 - v13
    v24 = v23 * v8
    v25 = v18 < v24
    v26 = ca.logic_and(v21, v25)
    v27 = ca.logic_not(v26)
    v28 = ca.SX(2.0)
    v29 = ca.if_else(v27, v28, 0)
    v30 = i7[0]
    v31 = ca.fabs(v30)
    v32 = v31 < v3
    v33 = ca.logic_and(v0, v32)
    v34 = i7[1]
    v35 = ca.fabs(v34)
    v36 = v35 < v3
    v37 = ca.logic_and(v33, v36)
    v38 = i7[2]
    v39 = ca.fabs(v38)
    v40 = v39 < v3
    v41 = ca.logic_and(v37, v40)
    v42 = i7[3]
    v43 = ca.fabs(v42)
    v44 = v43 < v3
    v45 = ca.logic_and(v41, v44)
    v46 = v45 != v0
    v47 = ca.SX(3.0)
    v48 = ca.if_else(v46, v47, 0)
    v49 = ca.if_else(v26, v48, 0)
    v50 = v29 + v49
    v51 = ca.if_else(v10, v50, 0)
    v52 = v12 + v51
    v53 = v52 == v18
    v54 = ca.logic_not(v53)
    v55 = i5[0]
    v56 = ca.fabs(v55)
    v57 = v56 < v3
    v58 = ca.logic_and(v0, v57)
    v59 = i5[1]
    v60 = ca.fabs(v59)
    v61 = v60 < v3
    v62 = ca.logic_and(v58, v61)
    v63 = v62 == v18
    v64 = v47 + v52
    v65 = ca.if_else(v63, v64, 0)
    v66 = ca.logic_not(v63)
    v67 = i0[0]
    v68 = v55 - v67
    v69 = v68 * v68
    v70 = i0[1]
    v71 = v59 - v70
    v72 = v71 * v71
    v73 = v69 + v72
    v74 = ca.sqrt(v73)
    v75 = ca.SX(1e-12)
    v76 = v75 * v22
    v77 = v74 <= v76
    v78 = v77 == v0
    v79 = ca.SX(7.0)
    v80 = ca.if_else(v78, v79, 0)
    v81 = ca.logic_not(v78)
    v82 = v55 - v67
    v83 = v82 * v82
    v84 = v59 - v70
    v85 = v84 * v84
    v86 = v83 + v85
    v87 = ca.sqrt(v86)
    v88 = v22 / v87
    v89 = v0 - v88
    v90 = v22 * v83
    v91 = ca.SX(-1.5)
    v92 = ca.constpow(v86, v91)
    v93 = v90 * v92
    v94 = v89 + v93
    v95 = ca.fabs(v94)
    v96 = v95 < v3
    v97 = ca.logic_and(v0, v96)
    v98 = v22 * v92
    v99 = v98 * v82
    v100 = v99 * v84
    v101 = ca.fabs(v100)
    v102 = v101 < v3
    v103 = ca.logic_and(v97, v102)
    v104 = ca.fabs(v100)
    v105 = v104 < v3
    v106 = ca.logic_and(v103, v105)
    v107 = v0 - v88
    v108 = v22 * v85
    v109 = v108 * v92
    v110 = v107 + v109
    v111 = ca.fabs(v110)
    v112 = v111 < v3
    v113 = ca.logic_and(v106, v112)
    v114 = v113 == v18
    v115 = ca.SX(9.0)
    v116 = ca.if_else(v114, v115, 0)
    v117 = ca.logic_not(v114)
    v118 = ca.if_else(v117, v52, 0)
    v119 = v116 + v118
    v120 = ca.if_else(v81, v119, 0)
    v121 = v80 + v120
    v122 = ca.if_else(v66, v121, 0)
    v123 = v65 + v122
    v124 = ca.if_else(v54, v123, 0)
    v126 = v124 == v18
    v128 = v0 <= v124
    v129 = v124 <= v47
    v130 = ca.logic_and(v128, v129)
    v132 = ca.if_else(v126, v67, 0)
    v133 = ca.logic_not(v126)
    v134 = ca.SX(-0.25)
    v135 = ca.if_else(v133, v134, 0)
    v136 = v132 + v135
    v138 = ca.if_else(v126, v70, 0)
    v140 = i0[2]
    v141 = ca.if_else(v126, v140, 0)
    v142 = ca.SX(-0.0131)
    v143 = ca.if_else(v133, v142, 0)
    v144 = v141 + v143
    v146 = i1[0]
    v147 = ca.if_else(v126, v146, 0)
    v148 = ca.logic_not(v126)
    v149 = ca.SX(0.105)
    v150 = ca.if_else(v148, v149, 0)
    v151 = v147 + v150
    v153 = i1[1]
    v154 = ca.if_else(v126, v153, 0)
    v155 = ca.SX(0.0039)
    v156 = ca.if_else(v148, v155, 0)
    v157 = v154 + v156
    v159 = i1[2]
    v160 = ca.if_else(v126, v159, 0)
    v161 = ca.SX(0.0428)
    v162 = ca.if_else(v148, v161, 0)
    v163 = v160 + v162
    v165 = ca.if_else(v126, v22, 0)
    v166 = ca.logic_not(v126)
    v167 = ca.SX(0.355)
    v168 = ca.if_else(v166, v167, 0)
    v169 = v165 + v168
    v171 = i3[0]
    v173 = i4[0]
    v175 = i4[1]
    v177 = i4[2]
    v179 = i4[3]
    v181 = i4[4]
    v183 = i4[5]
    v185 = ca.if_else(v130, v67, 0)
    v186 = ca.logic_not(v130)
    v187 = ca.if_else(v186, v134, 0)
    v188 = v185 + v187
    v190 = ca.if_else(v130, v70, 0)
    v192 = ca.if_else(v130, v55, 0)
    v194 = ca.if_else(v130, v59, 0)
    v196 = ca.if_else(v130, v22, 0)
    v197 = ca.logic_not(v130)
    v198 = ca.if_else(v197, v167, 0)
    v199 = v196 + v198
    return ca.Function('flexjac_catalogue_api_pinned_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6, i7], [ca.vertcat(v124), ca.vertcat(v126), ca.vertcat(v130), ca.vertcat(v136, v138, v144), ca.vertcat(v151, v157, v163), ca.vertcat(v169), ca.vertcat(v171), ca.vertcat(v173, v175, v177, v179, v181, v183), ca.vertcat(v188, v190), ca.vertcat(v192, v194), ca.vertcat(v199)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10'])


def _build_flexjac_catalogue_api_pinned_flexion_jacobian_outputs():
    """flexjac_catalogue_api_pinned_flexion_jacobian_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 2, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 11, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 1, 1)
    i11 = ca.SX.sym('i11', 11, 1)
    i12 = ca.SX.sym('i12', 4, 1)
    v0 = i9[0]
    v1 = i11[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = i10[0]
    v5 = i12[0]
    v6 = ca.if_else(v4, v5, 0)
    v7 = ca.logic_not(v4)
    v8 = ca.SX(float("nan"))
    v9 = ca.if_else(v7, v8, 0)
    v10 = v6 + v9
    v11 = ca.if_else(v3, v10, 0)
    v12 = v2 + v11
    v14 = i11[2]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i12[2]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i11[1]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i12[1]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i11[3]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i12[3]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i7[4]
    v49 = i7[5]
    v51 = i7[6]
    v53 = i7[7]
    v55 = i7[8]
    v57 = i7[9]
    v59 = i7[10]
    v61 = i8[0]
    return ca.Function('flexjac_catalogue_api_pinned_flexion_jacobian_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11, i12], [ca.reshape(ca.vertcat(v12, v23, v34, v45), 2, 2), ca.vertcat(v47), ca.vertcat(v49), ca.vertcat(v51), ca.vertcat(v53, v55), ca.vertcat(v57), ca.vertcat(v59), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11', 'i12'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7'])


def _build_flexjac_catalogue_api_pinned_forward_port_force_outputs():
    """flexjac_catalogue_api_pinned_forward_port_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 6, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    return ca.Function('flexjac_catalogue_api_pinned_forward_port_force_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_catalogue_api_pinned_predict_outputs():
    """flexjac_catalogue_api_pinned_predict_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_catalogue_api_pinned_predict_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_catalogue_api_clamped_estimate_outputs():
    """flexjac_catalogue_api_clamped_estimate_outputs: 49 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    v14 = ca.SX(1.0)
    v15 = ca.fabs(v12)
    v16 = ca.SX(float("inf"))
    v17 = v15 < v16
    v18 = v17 == v14
    v19 = ca.logic_and(v14, v18)
    v20 = ca.SX(0.0)
    v21 = ca.fabs(v12)
    v22 = v20 < v21
    v23 = ca.logic_and(v19, v22)
    v24 = ca.logic_not(v23)
    v25 = ca.if_else(v24, v14, 0)
    v26 = ca.fabs(v0)
    v27 = v26 < v16
    v28 = v27 == v14
    v29 = ca.logic_and(v14, v28)
    v30 = v0 * v21
    v31 = v20 < v30
    v32 = ca.logic_and(v29, v31)
    v33 = i2[0]
    v34 = v33 - v0
    v35 = v34 * v21
    v36 = v20 < v35
    v37 = ca.logic_and(v32, v36)
    v38 = ca.logic_not(v37)
    v39 = ca.SX(2.0)
    v40 = ca.if_else(v38, v39, 0)
    v41 = ca.if_else(v23, v40, 0)
    v42 = v25 + v41
    v43 = v42 == v20
    v44 = ca.logic_not(v43)
    v45 = ca.SX(3.0)
    v46 = v45 + v42
    v47 = ca.if_else(v44, v46, 0)
    return ca.Function('flexjac_catalogue_api_clamped_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v47)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_clamped_flexion_jacobian_choose():
    """flexjac_catalogue_api_clamped_flexion_jacobian_choose: 188 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 11, 1)
    v0 = ca.SX(1.0)
    v1 = i6[4]
    v2 = ca.fabs(v1)
    v3 = ca.SX(float("inf"))
    v4 = v2 < v3
    v5 = v4 == v0
    v6 = ca.logic_and(v0, v5)
    v7 = ca.SX(0.0)
    v8 = v7 < v1
    v9 = ca.logic_and(v6, v8)
    v10 = i2[0]
    v11 = v10 - v1
    v12 = v7 < v11
    v13 = ca.logic_and(v9, v12)
    v14 = ca.logic_not(v13)
    v15 = ca.SX(2.0)
    v16 = ca.if_else(v14, v15, 0)
    v17 = i6[0]
    v18 = ca.fabs(v17)
    v19 = v18 < v3
    v20 = ca.logic_and(v0, v19)
    v21 = i6[1]
    v22 = ca.fabs(v21)
    v23 = v22 < v3
    v24 = ca.logic_and(v20, v23)
    v25 = i6[2]
    v26 = ca.fabs(v25)
    v27 = v26 < v3
    v28 = ca.logic_and(v24, v27)
    v29 = i6[3]
    v30 = ca.fabs(v29)
    v31 = v30 < v3
    v32 = ca.logic_and(v28, v31)
    v33 = v32 != v0
    v34 = ca.SX(3.0)
    v35 = ca.if_else(v33, v34, 0)
    v36 = ca.if_else(v13, v35, 0)
    v37 = v16 + v36
    v38 = v37 == v7
    v39 = ca.logic_not(v38)
    v40 = i3[0]
    v41 = ca.fabs(v40)
    v42 = v41 < v3
    v43 = ca.logic_and(v0, v42)
    v44 = i3[1]
    v45 = ca.fabs(v44)
    v46 = v45 < v3
    v47 = ca.logic_and(v43, v46)
    v48 = v47 == v7
    v49 = v34 + v37
    v50 = ca.if_else(v48, v49, 0)
    v51 = ca.logic_not(v48)
    v52 = i0[0]
    v53 = v40 - v52
    v54 = v53 * v53
    v55 = i0[1]
    v56 = v44 - v55
    v57 = v56 * v56
    v58 = v54 + v57
    v59 = ca.sqrt(v58)
    v60 = ca.SX(1e-12)
    v61 = v60 * v10
    v62 = v59 <= v61
    v63 = v62 == v0
    v64 = ca.SX(7.0)
    v65 = ca.if_else(v63, v64, 0)
    v66 = ca.logic_not(v63)
    v67 = v40 - v52
    v68 = v67 * v67
    v69 = v44 - v55
    v70 = v69 * v69
    v71 = v68 + v70
    v72 = ca.sqrt(v71)
    v73 = v10 / v72
    v74 = v0 - v73
    v75 = v10 * v68
    v76 = ca.SX(-1.5)
    v77 = ca.constpow(v71, v76)
    v78 = v75 * v77
    v79 = v74 + v78
    v80 = ca.fabs(v79)
    v81 = v80 < v3
    v82 = ca.logic_and(v0, v81)
    v83 = v10 * v77
    v84 = v83 * v67
    v85 = v84 * v69
    v86 = ca.fabs(v85)
    v87 = v86 < v3
    v88 = ca.logic_and(v82, v87)
    v89 = ca.fabs(v85)
    v90 = v89 < v3
    v91 = ca.logic_and(v88, v90)
    v92 = v0 - v73
    v93 = v10 * v70
    v94 = v93 * v77
    v95 = v92 + v94
    v96 = ca.fabs(v95)
    v97 = v96 < v3
    v98 = ca.logic_and(v91, v97)
    v99 = v98 == v7
    v100 = ca.SX(9.0)
    v101 = ca.if_else(v99, v100, 0)
    v102 = ca.logic_not(v99)
    v103 = ca.if_else(v102, v37, 0)
    v104 = v101 + v103
    v105 = ca.if_else(v66, v104, 0)
    v106 = v65 + v105
    v107 = ca.if_else(v51, v106, 0)
    v108 = v50 + v107
    v109 = ca.if_else(v39, v108, 0)
    v111 = v109 == v7
    v113 = v0 <= v109
    v114 = v109 <= v34
    v115 = ca.logic_and(v113, v114)
    v117 = ca.if_else(v111, v52, 0)
    v118 = ca.logic_not(v111)
    v119 = ca.SX(-0.25)
    v120 = ca.if_else(v118, v119, 0)
    v121 = v117 + v120
    v123 = ca.if_else(v111, v55, 0)
    v125 = i0[2]
    v126 = ca.if_else(v111, v125, 0)
    v127 = ca.SX(-0.0131)
    v128 = ca.if_else(v118, v127, 0)
    v129 = v126 + v128
    v131 = i1[0]
    v132 = ca.if_else(v111, v131, 0)
    v133 = ca.logic_not(v111)
    v134 = ca.SX(0.105)
    v135 = ca.if_else(v133, v134, 0)
    v136 = v132 + v135
    v138 = i1[1]
    v139 = ca.if_else(v111, v138, 0)
    v140 = ca.SX(0.0039)
    v141 = ca.if_else(v133, v140, 0)
    v142 = v139 + v141
    v144 = i1[2]
    v145 = ca.if_else(v111, v144, 0)
    v146 = ca.SX(0.0428)
    v147 = ca.if_else(v133, v146, 0)
    v148 = v145 + v147
    v150 = ca.if_else(v111, v10, 0)
    v151 = ca.logic_not(v111)
    v152 = ca.SX(0.355)
    v153 = ca.if_else(v151, v152, 0)
    v154 = v150 + v153
    v158 = i4[0]
    v160 = i5[0]
    v162 = i5[1]
    v164 = i5[2]
    v166 = i5[3]
    v168 = i5[4]
    v170 = i5[5]
    v172 = ca.if_else(v115, v52, 0)
    v173 = ca.logic_not(v115)
    v174 = ca.if_else(v173, v119, 0)
    v175 = v172 + v174
    v177 = ca.if_else(v115, v55, 0)
    v179 = ca.if_else(v115, v40, 0)
    v181 = ca.if_else(v115, v44, 0)
    v183 = ca.if_else(v115, v10, 0)
    v184 = ca.logic_not(v115)
    v185 = ca.if_else(v184, v152, 0)
    v186 = v183 + v185
    return ca.Function('flexjac_catalogue_api_clamped_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v109), ca.vertcat(v111), ca.vertcat(v115), ca.vertcat(v121, v123, v129), ca.vertcat(v136, v142, v148), ca.vertcat(v154), ca.vertcat(v40, v44), ca.vertcat(v158), ca.vertcat(v160, v162, v164, v166, v168, v170), ca.vertcat(v175, v177), ca.vertcat(v179, v181), ca.vertcat(v186)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11'])


def _build_flexjac_catalogue_api_clamped_flexion_jacobian_outputs():
    """flexjac_catalogue_api_clamped_flexion_jacobian_outputs: 63 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 11, 1)
    i7 = ca.SX.sym('i7', 1, 1)
    i8 = ca.SX.sym('i8', 1, 1)
    i9 = ca.SX.sym('i9', 1, 1)
    i10 = ca.SX.sym('i10', 11, 1)
    i11 = ca.SX.sym('i11', 4, 1)
    v0 = i8[0]
    v1 = i10[0]
    v2 = ca.if_else(v0, v1, 0)
    v3 = ca.logic_not(v0)
    v4 = i9[0]
    v5 = i11[0]
    v6 = ca.if_else(v4, v5, 0)
    v7 = ca.logic_not(v4)
    v8 = ca.SX(float("nan"))
    v9 = ca.if_else(v7, v8, 0)
    v10 = v6 + v9
    v11 = ca.if_else(v3, v10, 0)
    v12 = v2 + v11
    v14 = i10[2]
    v15 = ca.if_else(v0, v14, 0)
    v16 = ca.logic_not(v0)
    v17 = i11[2]
    v18 = ca.if_else(v4, v17, 0)
    v19 = ca.logic_not(v4)
    v20 = ca.if_else(v19, v8, 0)
    v21 = v18 + v20
    v22 = ca.if_else(v16, v21, 0)
    v23 = v15 + v22
    v25 = i10[1]
    v26 = ca.if_else(v0, v25, 0)
    v27 = ca.logic_not(v0)
    v28 = i11[1]
    v29 = ca.if_else(v4, v28, 0)
    v30 = ca.logic_not(v4)
    v31 = ca.if_else(v30, v8, 0)
    v32 = v29 + v31
    v33 = ca.if_else(v27, v32, 0)
    v34 = v26 + v33
    v36 = i10[3]
    v37 = ca.if_else(v0, v36, 0)
    v38 = ca.logic_not(v0)
    v39 = i11[3]
    v40 = ca.if_else(v4, v39, 0)
    v41 = ca.logic_not(v4)
    v42 = ca.if_else(v41, v8, 0)
    v43 = v40 + v42
    v44 = ca.if_else(v38, v43, 0)
    v45 = v37 + v44
    v47 = i6[4]
    v49 = i6[5]
    v51 = i6[6]
    v53 = i6[7]
    v55 = i6[8]
    v57 = i6[9]
    v59 = i6[10]
    v61 = i7[0]
    return ca.Function('flexjac_catalogue_api_clamped_flexion_jacobian_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11], [ca.reshape(ca.vertcat(v12, v23, v34, v45), 2, 2), ca.vertcat(v47), ca.vertcat(v49), ca.vertcat(v51), ca.vertcat(v53, v55), ca.vertcat(v57), ca.vertcat(v59), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8', 'i9', 'i10', 'i11'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7'])


def _build_flexjac_catalogue_api_clamped_forward_port_force_outputs():
    """flexjac_catalogue_api_clamped_forward_port_force_outputs: 12 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 6, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    return ca.Function('flexjac_catalogue_api_clamped_forward_port_force_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4'])


def _build_flexjac_catalogue_api_clamped_predict_outputs():
    """flexjac_catalogue_api_clamped_predict_outputs: 14 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 7, 1)
    v0 = i6[0]
    v2 = i6[1]
    v4 = i6[2]
    v6 = i6[3]
    v8 = i6[4]
    v10 = i6[5]
    v12 = i6[6]
    return ca.Function('flexjac_catalogue_api_clamped_predict_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0, v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5'])


def _build_flexjac_catalogue_api_lever_jacobian_outputs():
    """flexjac_catalogue_api_lever_jacobian_outputs: 8 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 1)
    i1 = ca.SX.sym('i1', 2, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 4, 1)
    v0 = i3[0]
    v2 = i3[2]
    v4 = i3[1]
    v6 = i3[3]
    return ca.Function('flexjac_catalogue_api_lever_jacobian_outputs', [i0, i1, i2, i3], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2)], ['i0', 'i1', 'i2', 'i3'], ['o0'])


def _build_flexjac_catalogue_api_motion_error_outputs():
    """flexjac_catalogue_api_motion_error_outputs: 4 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 2, 2)
    i1 = ca.SX.sym('i1', 2, 2)
    i2 = ca.SX.sym('i2', 2, 1)
    v0 = i2[0]
    v2 = i2[1]
    return ca.Function('flexjac_catalogue_api_motion_error_outputs', [i0, i1, i2], [ca.vertcat(v0), ca.vertcat(v2)], ['i0', 'i1', 'i2'], ['o0', 'o1'])


_BUILDERS = {
    'flexjac_catalogue_api_pinned_estimate_outputs': _build_flexjac_catalogue_api_pinned_estimate_outputs,
    'flexjac_catalogue_api_pinned_flexion_jacobian_choose': _build_flexjac_catalogue_api_pinned_flexion_jacobian_choose,
    'flexjac_catalogue_api_pinned_flexion_jacobian_outputs': _build_flexjac_catalogue_api_pinned_flexion_jacobian_outputs,
    'flexjac_catalogue_api_pinned_forward_port_force_outputs': _build_flexjac_catalogue_api_pinned_forward_port_force_outputs,
    'flexjac_catalogue_api_pinned_predict_outputs': _build_flexjac_catalogue_api_pinned_predict_outputs,
    'flexjac_catalogue_api_clamped_estimate_outputs': _build_flexjac_catalogue_api_clamped_estimate_outputs,
    'flexjac_catalogue_api_clamped_flexion_jacobian_choose': _build_flexjac_catalogue_api_clamped_flexion_jacobian_choose,
    'flexjac_catalogue_api_clamped_flexion_jacobian_outputs': _build_flexjac_catalogue_api_clamped_flexion_jacobian_outputs,
    'flexjac_catalogue_api_clamped_forward_port_force_outputs': _build_flexjac_catalogue_api_clamped_forward_port_force_outputs,
    'flexjac_catalogue_api_clamped_predict_outputs': _build_flexjac_catalogue_api_clamped_predict_outputs,
    'flexjac_catalogue_api_lever_jacobian_outputs': _build_flexjac_catalogue_api_lever_jacobian_outputs,
    'flexjac_catalogue_api_motion_error_outputs': _build_flexjac_catalogue_api_motion_error_outputs,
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
    'flexjac_catalogue_api_pinned_estimate': ('flexjac_catalogue_pinned_estimate', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1), ('bending_tol', 1, 1)], 5, ('port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_pinned_flexion_jacobian': ('flexjac_catalogue_pinned_flexion_jacobian', 'flexjac_catalogue_lever_jacobian', [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1), ('port_hint', 2, 1), ('bending_tol', 1, 1)], 5, ('J', 'port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_pinned_forward_port_force': ('flexjac_catalogue_pinned_forward_port_force', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_catalogue_api_pinned_predict': ('flexjac_catalogue_pinned_predict', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
    'flexjac_catalogue_api_clamped_estimate': ('flexjac_catalogue_clamped_estimate', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('port_position', 2, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position_estimate', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_clamped_flexion_jacobian': ('flexjac_catalogue_clamped_flexion_jacobian', 'flexjac_catalogue_lever_jacobian', [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('length', 1, 1), ('port_position', 2, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('J', 'port_arc_length', 'port_force_over_ei', 'port_deflection', 'port_position_estimate', 'chord_angle', 'slope_difference', 'status')),
    'flexjac_catalogue_api_clamped_forward_port_force': ('flexjac_catalogue_clamped_forward_port_force', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('force_over_ei', 1, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'residual_eq18')),
    'flexjac_catalogue_api_clamped_predict': ('flexjac_catalogue_clamped_predict', None, [('wrist_pose', 3, 1), ('port_position', 2, 1), ('tip_force', 2, 1), ('length', 1, 1), ('ei', 1, 1), ('params', 6, 1)], 6, ('tip_position', 'tip_angle', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'residual')),
    'flexjac_catalogue_api_lever_jacobian': ('flexjac_catalogue_lever_jacobian', None, [('wrist_position', 2, 1), ('port_position', 2, 1), ('length', 1, 1)], 3, ('J',)),
    'flexjac_catalogue_api_motion_error': ('flexjac_catalogue_motion_error', None, [('j_true', 2, 2), ('j_est', 2, 2)], 2, ('motion_error', 'det_j_est')),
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
