"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the
installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each calls its flat function (and, deciding a path, the flat function and the lever again)
through the stages below, which hold only what the named function adds (shapes, names, the
path code and its branches).

Functions (operations = CasADi instructions):
  flexjac_catalogue_api_pinned_estimate_outputs             63 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_choose      214 operations
  flexjac_catalogue_api_pinned_flexion_jacobian_outputs     63 operations
  flexjac_catalogue_api_pinned_forward_port_force_outputs   12 operations
  flexjac_catalogue_api_pinned_predict_outputs              14 operations
  flexjac_catalogue_api_clamped_estimate_outputs            62 operations
  flexjac_catalogue_api_clamped_flexion_jacobian_choose     201 operations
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
    """flexjac_catalogue_api_pinned_estimate_outputs: 63 operations."""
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
    v33 = i5[0]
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
    return ca.Function('flexjac_catalogue_api_pinned_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v61)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_pinned_flexion_jacobian_choose():
    """flexjac_catalogue_api_pinned_flexion_jacobian_choose: 214 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 6, 1)
    i5 = ca.SX.sym('i5', 2, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 11, 1)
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
    v15 = i7[10]
    v16 = ca.fabs(v15)
    v17 = v16 < v4
    v18 = v17 == v6
    v19 = ca.logic_and(v6, v18)
    v20 = i6[0]
    v21 = ca.fabs(v15)
    v22 = v20 < v21
    v23 = ca.logic_and(v19, v22)
    v24 = ca.logic_not(v23)
    v25 = ca.if_else(v24, v6, 0)
    v26 = i7[4]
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
    v41 = i7[0]
    v42 = ca.fabs(v41)
    v43 = v42 < v4
    v44 = ca.logic_and(v6, v43)
    v45 = i7[1]
    v46 = ca.fabs(v45)
    v47 = v46 < v4
    v48 = ca.logic_and(v44, v47)
    v49 = i7[2]
    v50 = ca.fabs(v49)
    v51 = v50 < v4
    v52 = ca.logic_and(v48, v51)
    v53 = i7[3]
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
    v66 = i5[0]
    v67 = ca.fabs(v66)
    v68 = v67 < v4
    v69 = ca.logic_and(v6, v68)
    v70 = i5[1]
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
    v184 = i3[0]
    v186 = i4[0]
    v188 = i4[1]
    v190 = i4[2]
    v192 = i4[3]
    v194 = i4[4]
    v196 = i4[5]
    v198 = ca.if_else(v143, v78, 0)
    v199 = ca.logic_not(v143)
    v200 = ca.if_else(v199, v147, 0)
    v201 = v198 + v200
    v203 = ca.if_else(v143, v81, 0)
    v205 = ca.if_else(v143, v66, 0)
    v207 = ca.if_else(v143, v70, 0)
    v209 = ca.if_else(v143, v1, 0)
    v210 = ca.logic_not(v143)
    v211 = ca.if_else(v210, v180, 0)
    v212 = v209 + v211
    return ca.Function('flexjac_catalogue_api_pinned_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6, i7], [ca.vertcat(v137), ca.vertcat(v139), ca.vertcat(v143), ca.vertcat(v149, v151, v157), ca.vertcat(v164, v170, v176), ca.vertcat(v182), ca.vertcat(v184), ca.vertcat(v186, v188, v190, v192, v194, v196), ca.vertcat(v201, v203), ca.vertcat(v205, v207), ca.vertcat(v212)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10'])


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
    """flexjac_catalogue_api_clamped_estimate_outputs: 62 operations."""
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
    v33 = ca.fabs(v12)
    v34 = v14 < v33
    v35 = ca.logic_and(v32, v34)
    v36 = ca.logic_not(v35)
    v37 = ca.if_else(v36, v20, 0)
    v38 = ca.fabs(v0)
    v39 = v38 < v18
    v40 = v39 == v20
    v41 = ca.logic_and(v20, v40)
    v42 = v0 * v33
    v43 = v14 < v42
    v44 = ca.logic_and(v41, v43)
    v45 = v15 - v0
    v46 = v45 * v33
    v47 = v14 < v46
    v48 = ca.logic_and(v44, v47)
    v49 = ca.logic_not(v48)
    v50 = ca.SX(2.0)
    v51 = ca.if_else(v49, v50, 0)
    v52 = ca.if_else(v35, v51, 0)
    v53 = v37 + v52
    v54 = v53 == v14
    v55 = ca.logic_not(v54)
    v56 = ca.SX(3.0)
    v57 = v56 + v53
    v58 = ca.if_else(v55, v57, 0)
    v59 = ca.if_else(v28, v58, 0)
    v60 = v27 + v59
    return ca.Function('flexjac_catalogue_api_clamped_estimate_outputs', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6, v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v60)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6'])


def _build_flexjac_catalogue_api_clamped_flexion_jacobian_choose():
    """flexjac_catalogue_api_clamped_flexion_jacobian_choose: 201 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 1, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 6, 1)
    i6 = ca.SX.sym('i6', 11, 1)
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
    v15 = i6[4]
    v16 = ca.fabs(v15)
    v17 = v16 < v4
    v18 = v17 == v6
    v19 = ca.logic_and(v6, v18)
    v20 = v0 < v15
    v21 = ca.logic_and(v19, v20)
    v22 = v1 - v15
    v23 = v0 < v22
    v24 = ca.logic_and(v21, v23)
    v25 = ca.logic_not(v24)
    v26 = ca.SX(2.0)
    v27 = ca.if_else(v25, v26, 0)
    v28 = i6[0]
    v29 = ca.fabs(v28)
    v30 = v29 < v4
    v31 = ca.logic_and(v6, v30)
    v32 = i6[1]
    v33 = ca.fabs(v32)
    v34 = v33 < v4
    v35 = ca.logic_and(v31, v34)
    v36 = i6[2]
    v37 = ca.fabs(v36)
    v38 = v37 < v4
    v39 = ca.logic_and(v35, v38)
    v40 = i6[3]
    v41 = ca.fabs(v40)
    v42 = v41 < v4
    v43 = ca.logic_and(v39, v42)
    v44 = v43 != v6
    v45 = ca.SX(3.0)
    v46 = ca.if_else(v44, v45, 0)
    v47 = ca.if_else(v24, v46, 0)
    v48 = v27 + v47
    v49 = v48 == v0
    v50 = ca.logic_not(v49)
    v51 = i3[0]
    v52 = ca.fabs(v51)
    v53 = v52 < v4
    v54 = ca.logic_and(v6, v53)
    v55 = i3[1]
    v56 = ca.fabs(v55)
    v57 = v56 < v4
    v58 = ca.logic_and(v54, v57)
    v59 = v58 == v0
    v60 = v45 + v48
    v61 = ca.if_else(v59, v60, 0)
    v62 = ca.logic_not(v59)
    v63 = i0[0]
    v64 = v51 - v63
    v65 = v64 * v64
    v66 = i0[1]
    v67 = v55 - v66
    v68 = v67 * v67
    v69 = v65 + v68
    v70 = ca.sqrt(v69)
    v71 = ca.SX(1e-12)
    v72 = v71 * v1
    v73 = v70 <= v72
    v74 = v73 == v6
    v75 = ca.SX(7.0)
    v76 = ca.if_else(v74, v75, 0)
    v77 = ca.logic_not(v74)
    v78 = v51 - v63
    v79 = v78 * v78
    v80 = v55 - v66
    v81 = v80 * v80
    v82 = v79 + v81
    v83 = ca.sqrt(v82)
    v84 = v1 / v83
    v85 = v6 - v84
    v86 = v1 * v79
    v87 = ca.SX(-1.5)
    v88 = ca.constpow(v82, v87)
    v89 = v86 * v88
    v90 = v85 + v89
    v91 = ca.fabs(v90)
    v92 = v91 < v4
    v93 = ca.logic_and(v6, v92)
    v94 = v1 * v88
    v95 = v94 * v78
    v96 = v95 * v80
    v97 = ca.fabs(v96)
    v98 = v97 < v4
    v99 = ca.logic_and(v93, v98)
    v100 = ca.fabs(v96)
    v101 = v100 < v4
    v102 = ca.logic_and(v99, v101)
    v103 = v6 - v84
    v104 = v1 * v81
    v105 = v104 * v88
    v106 = v103 + v105
    v107 = ca.fabs(v106)
    v108 = v107 < v4
    v109 = ca.logic_and(v102, v108)
    v110 = v109 == v0
    v111 = ca.SX(9.0)
    v112 = ca.if_else(v110, v111, 0)
    v113 = ca.logic_not(v110)
    v114 = ca.if_else(v113, v48, 0)
    v115 = v112 + v114
    v116 = ca.if_else(v77, v115, 0)
    v117 = v76 + v116
    v118 = ca.if_else(v62, v117, 0)
    v119 = v61 + v118
    v120 = ca.if_else(v50, v119, 0)
    v121 = ca.if_else(v14, v120, 0)
    v122 = v13 + v121
    v124 = v122 == v0
    v126 = v6 <= v122
    v127 = v122 <= v45
    v128 = ca.logic_and(v126, v127)
    v130 = ca.if_else(v124, v63, 0)
    v131 = ca.logic_not(v124)
    v132 = ca.SX(-0.25)
    v133 = ca.if_else(v131, v132, 0)
    v134 = v130 + v133
    v136 = ca.if_else(v124, v66, 0)
    v138 = i0[2]
    v139 = ca.if_else(v124, v138, 0)
    v140 = ca.SX(-0.0131)
    v141 = ca.if_else(v131, v140, 0)
    v142 = v139 + v141
    v144 = i1[0]
    v145 = ca.if_else(v124, v144, 0)
    v146 = ca.logic_not(v124)
    v147 = ca.SX(0.105)
    v148 = ca.if_else(v146, v147, 0)
    v149 = v145 + v148
    v151 = i1[1]
    v152 = ca.if_else(v124, v151, 0)
    v153 = ca.SX(0.0039)
    v154 = ca.if_else(v146, v153, 0)
    v155 = v152 + v154
    v157 = i1[2]
    v158 = ca.if_else(v124, v157, 0)
    v159 = ca.SX(0.0428)
    v160 = ca.if_else(v146, v159, 0)
    v161 = v158 + v160
    v163 = ca.if_else(v124, v1, 0)
    v164 = ca.logic_not(v124)
    v165 = ca.SX(0.355)
    v166 = ca.if_else(v164, v165, 0)
    v167 = v163 + v166
    v171 = i4[0]
    v173 = i5[0]
    v175 = i5[1]
    v177 = i5[2]
    v179 = i5[3]
    v181 = i5[4]
    v183 = i5[5]
    v185 = ca.if_else(v128, v63, 0)
    v186 = ca.logic_not(v128)
    v187 = ca.if_else(v186, v132, 0)
    v188 = v185 + v187
    v190 = ca.if_else(v128, v66, 0)
    v192 = ca.if_else(v128, v51, 0)
    v194 = ca.if_else(v128, v55, 0)
    v196 = ca.if_else(v128, v1, 0)
    v197 = ca.logic_not(v128)
    v198 = ca.if_else(v197, v165, 0)
    v199 = v196 + v198
    return ca.Function('flexjac_catalogue_api_clamped_flexion_jacobian_choose', [i0, i1, i2, i3, i4, i5, i6], [ca.vertcat(v122), ca.vertcat(v124), ca.vertcat(v128), ca.vertcat(v134, v136, v142), ca.vertcat(v149, v155, v161), ca.vertcat(v167), ca.vertcat(v51, v55), ca.vertcat(v171), ca.vertcat(v173, v175, v177, v179, v181, v183), ca.vertcat(v188, v190), ca.vertcat(v192, v194), ca.vertcat(v199)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11'])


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
