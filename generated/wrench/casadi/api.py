"""GENERATED FILE - do not edit. Generated from derive/ by `make regenerate`.

The named functions of flexjac.casadi_function (derive/planar/casadi_api.py), rebuilt on the
installed CasADi (3.6 or newer) over the flat functions of functions.py beside this file:
each calls its flat function (and, deciding a path, the flat function and the lever again)
through the stages below, which hold only what the named function adds (shapes, names, the
path code and its branches).

Functions (operations = CasADi instructions):
  flexjac_wrench_api_pinned_inversion_outputs     36 operations
  flexjac_wrench_api_clamped_inversion_outputs    26 operations
  flexjac_wrench_api_fuse_outputs                 196 operations
  flexjac_wrench_api_information_outputs          50 operations
  flexjac_wrench_api_fuse_clamped_outputs         200 operations
  flexjac_wrench_api_information_clamped_outputs  72 operations
"""

# ruff: noqa

NAMES = (
    'flexjac_wrench_api_pinned_inversion_outputs',
    'flexjac_wrench_api_clamped_inversion_outputs',
    'flexjac_wrench_api_fuse_outputs',
    'flexjac_wrench_api_information_outputs',
    'flexjac_wrench_api_fuse_clamped_outputs',
    'flexjac_wrench_api_information_clamped_outputs',
)


def _build_flexjac_wrench_api_pinned_inversion_outputs():
    """flexjac_wrench_api_pinned_inversion_outputs: 36 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 18, 1)
    v0 = i5[0]
    v2 = i5[2]
    v4 = i5[1]
    v6 = i5[3]
    v8 = i5[4]
    v10 = i5[5]
    v12 = i5[6]
    v14 = i5[7]
    v16 = i5[8]
    v18 = i5[9]
    v20 = i5[10]
    v22 = i5[11]
    v24 = i5[12]
    v26 = i5[13]
    v28 = i5[14]
    v30 = i5[15]
    v32 = i5[16]
    v34 = i5[17]
    return ca.Function('flexjac_wrench_api_pinned_inversion_outputs', [i0, i1, i2, i3, i4, i5], [ca.reshape(ca.vertcat(v0, v2, v4, v6), 2, 2), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v14), ca.vertcat(v16), ca.vertcat(v18, v20), ca.vertcat(v22), ca.vertcat(v24), ca.vertcat(v26), ca.vertcat(v28), ca.vertcat(v30), ca.vertcat(v32), ca.vertcat(v34)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13'])


def _build_flexjac_wrench_api_clamped_inversion_outputs():
    """flexjac_wrench_api_clamped_inversion_outputs: 26 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 2, 1)
    i3 = ca.SX.sym('i3', 1, 1)
    i4 = ca.SX.sym('i4', 1, 1)
    i5 = ca.SX.sym('i5', 13, 1)
    v0 = i5[0]
    v2 = i5[1]
    v4 = i5[2]
    v6 = i5[3]
    v8 = i5[4]
    v10 = i5[5]
    v12 = i5[6]
    v14 = i5[7]
    v16 = i5[8]
    v18 = i5[9]
    v20 = i5[10]
    v22 = i5[11]
    v24 = i5[12]
    return ca.Function('flexjac_wrench_api_clamped_inversion_outputs', [i0, i1, i2, i3, i4, i5], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12, v14), ca.vertcat(v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22), ca.vertcat(v24)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11'])


def _build_flexjac_wrench_api_fuse_outputs():
    """flexjac_wrench_api_fuse_outputs: 196 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 11, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 5, 1)
    i8 = ca.SX.sym('i8', 98, 1)
    v0 = i8[0]
    v2 = i8[1]
    v4 = i8[2]
    v6 = i8[3]
    v8 = i8[4]
    v10 = i8[5]
    v12 = i8[7]
    v14 = i8[6]
    v16 = i8[8]
    v18 = i8[9]
    v20 = i8[10]
    v22 = i8[11]
    v24 = i8[12]
    v26 = i8[13]
    v28 = i8[14]
    v30 = i8[15]
    v32 = i8[16]
    v34 = i8[17]
    v36 = i8[18]
    v38 = i8[19]
    v40 = i8[20]
    v42 = i8[21]
    v44 = i8[22]
    v46 = i8[23]
    v48 = i8[24]
    v50 = i8[25]
    v52 = i8[26]
    v54 = i8[27]
    v56 = i8[28]
    v58 = i8[29]
    v60 = i8[30]
    v62 = i8[31]
    v64 = i8[32]
    v66 = i8[33]
    v68 = i8[34]
    v70 = i8[35]
    v72 = i8[36]
    v74 = i8[37]
    v76 = i8[38]
    v78 = i8[39]
    v80 = i8[40]
    v82 = i8[41]
    v84 = i8[42]
    v86 = i8[43]
    v88 = i8[44]
    v90 = i8[45]
    v92 = i8[46]
    v94 = i8[47]
    v96 = i8[48]
    v98 = i8[49]
    v100 = i8[50]
    v102 = i8[51]
    v104 = i8[52]
    v106 = i8[53]
    v108 = i8[54]
    v110 = i8[55]
    v112 = i8[56]
    v114 = i8[57]
    v116 = i8[58]
    v118 = i8[59]
    v120 = i8[60]
    v122 = i8[61]
    v124 = i8[62]
    v126 = i8[63]
    v128 = i8[64]
    v130 = i8[65]
    v132 = i8[66]
    v134 = i8[67]
    v136 = i8[68]
    v138 = i8[69]
    v140 = i8[70]
    v142 = i8[71]
    v144 = i8[72]
    v146 = i8[73]
    v148 = i8[74]
    v150 = i8[75]
    v152 = i8[76]
    v154 = i8[77]
    v156 = i8[78]
    v158 = i8[79]
    v160 = i8[80]
    v162 = i8[81]
    v164 = i8[82]
    v166 = i8[83]
    v168 = i8[84]
    v170 = i8[85]
    v172 = i8[86]
    v174 = i8[87]
    v176 = i8[88]
    v178 = i8[89]
    v180 = i8[90]
    v182 = i8[91]
    v184 = i8[92]
    v186 = i8[93]
    v188 = i8[94]
    v190 = i8[95]
    v192 = i8[96]
    v194 = i8[97]
    return ca.Function('flexjac_wrench_api_fuse_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.reshape(ca.vertcat(v10, v12, v14, v16), 2, 2), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22), ca.vertcat(v24), ca.vertcat(v26), ca.vertcat(v28), ca.vertcat(v30), ca.vertcat(v32), ca.vertcat(v34), ca.vertcat(v36), ca.vertcat(v38), ca.vertcat(v40), ca.vertcat(v42), ca.vertcat(v44), ca.vertcat(v46), ca.vertcat(v48), ca.vertcat(v50), ca.vertcat(v52), ca.vertcat(v54), ca.vertcat(v56), ca.vertcat(v58), ca.vertcat(v60), ca.vertcat(v62), ca.vertcat(v64), ca.vertcat(v66), ca.vertcat(v68), ca.vertcat(v70), ca.vertcat(v72), ca.vertcat(v74), ca.vertcat(v76), ca.vertcat(v78), ca.vertcat(v80), ca.vertcat(v82), ca.vertcat(v84), ca.vertcat(v86), ca.vertcat(v88), ca.vertcat(v90), ca.vertcat(v92), ca.vertcat(v94), ca.vertcat(v96), ca.vertcat(v98), ca.vertcat(v100), ca.vertcat(v102), ca.vertcat(v104), ca.vertcat(v106), ca.vertcat(v108, v110), ca.vertcat(v112, v114), ca.vertcat(v116), ca.vertcat(v118), ca.vertcat(v120), ca.vertcat(v122), ca.vertcat(v124), ca.vertcat(v126), ca.vertcat(v128), ca.vertcat(v130), ca.vertcat(v132), ca.vertcat(v134), ca.vertcat(v136), ca.vertcat(v138), ca.vertcat(v140), ca.vertcat(v142), ca.vertcat(v144), ca.vertcat(v146), ca.vertcat(v148), ca.vertcat(v150), ca.vertcat(v152), ca.vertcat(v154), ca.vertcat(v156), ca.vertcat(v158), ca.vertcat(v160), ca.vertcat(v162), ca.vertcat(v164), ca.vertcat(v166), ca.vertcat(v168), ca.vertcat(v170), ca.vertcat(v172), ca.vertcat(v174), ca.vertcat(v176), ca.vertcat(v178), ca.vertcat(v180), ca.vertcat(v182), ca.vertcat(v184), ca.vertcat(v186), ca.vertcat(v188), ca.vertcat(v190), ca.vertcat(v192), ca.vertcat(v194)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13', 'o14', 'o15', 'o16', 'o17', 'o18', 'o19', 'o20', 'o21', 'o22', 'o23', 'o24', 'o25', 'o26', 'o27', 'o28', 'o29', 'o30', 'o31', 'o32', 'o33', 'o34', 'o35', 'o36', 'o37', 'o38', 'o39', 'o40', 'o41', 'o42', 'o43', 'o44', 'o45', 'o46', 'o47', 'o48', 'o49', 'o50', 'o51', 'o52', 'o53', 'o54', 'o55', 'o56', 'o57', 'o58', 'o59', 'o60', 'o61', 'o62', 'o63', 'o64', 'o65', 'o66', 'o67', 'o68', 'o69', 'o70', 'o71', 'o72', 'o73', 'o74', 'o75', 'o76', 'o77', 'o78', 'o79', 'o80', 'o81', 'o82', 'o83', 'o84', 'o85', 'o86', 'o87', 'o88', 'o89', 'o90', 'o91', 'o92'])


def _build_flexjac_wrench_api_information_outputs():
    """flexjac_wrench_api_information_outputs: 50 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 11, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 5, 1)
    i8 = ca.SX.sym('i8', 25, 1)
    v0 = i8[0]
    v2 = i8[1]
    v4 = i8[2]
    v6 = i8[3]
    v8 = i8[4]
    v10 = i8[5]
    v12 = i8[6]
    v14 = i8[7]
    v16 = i8[8]
    v18 = i8[9]
    v20 = i8[10]
    v22 = i8[11]
    v24 = i8[12]
    v26 = i8[13]
    v28 = i8[14]
    v30 = i8[15]
    v32 = i8[16]
    v34 = i8[17]
    v36 = i8[18]
    v38 = i8[19]
    v40 = i8[20]
    v42 = i8[21]
    v44 = i8[22]
    v46 = i8[23]
    v48 = i8[24]
    return ca.Function('flexjac_wrench_api_information_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v14), ca.vertcat(v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22), ca.vertcat(v24), ca.vertcat(v26), ca.vertcat(v28), ca.vertcat(v30), ca.vertcat(v32), ca.vertcat(v34), ca.vertcat(v36), ca.vertcat(v38), ca.vertcat(v40), ca.vertcat(v42), ca.vertcat(v44), ca.vertcat(v46), ca.vertcat(v48)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13', 'o14', 'o15', 'o16', 'o17', 'o18', 'o19', 'o20', 'o21', 'o22', 'o23', 'o24'])


def _build_flexjac_wrench_api_fuse_clamped_outputs():
    """flexjac_wrench_api_fuse_clamped_outputs: 200 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 11, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 6, 1)
    i8 = ca.SX.sym('i8', 100, 1)
    v0 = i8[0]
    v2 = i8[1]
    v4 = i8[2]
    v6 = i8[3]
    v8 = i8[4]
    v10 = i8[5]
    v12 = i8[6]
    v14 = i8[7]
    v16 = i8[8]
    v18 = i8[9]
    v20 = i8[10]
    v22 = i8[11]
    v24 = i8[12]
    v26 = i8[13]
    v28 = i8[14]
    v30 = i8[15]
    v32 = i8[16]
    v34 = i8[17]
    v36 = i8[18]
    v38 = i8[19]
    v40 = i8[20]
    v42 = i8[21]
    v44 = i8[22]
    v46 = i8[23]
    v48 = i8[24]
    v50 = i8[25]
    v52 = i8[26]
    v54 = i8[27]
    v56 = i8[28]
    v58 = i8[29]
    v60 = i8[30]
    v62 = i8[31]
    v64 = i8[32]
    v66 = i8[33]
    v68 = i8[34]
    v70 = i8[35]
    v72 = i8[36]
    v74 = i8[37]
    v76 = i8[38]
    v78 = i8[39]
    v80 = i8[40]
    v82 = i8[41]
    v84 = i8[42]
    v86 = i8[43]
    v88 = i8[44]
    v90 = i8[45]
    v92 = i8[46]
    v94 = i8[47]
    v96 = i8[48]
    v98 = i8[49]
    v100 = i8[50]
    v102 = i8[51]
    v104 = i8[52]
    v106 = i8[53]
    v108 = i8[54]
    v110 = i8[55]
    v112 = i8[56]
    v114 = i8[57]
    v116 = i8[58]
    v118 = i8[59]
    v120 = i8[60]
    v122 = i8[61]
    v124 = i8[62]
    v126 = i8[63]
    v128 = i8[64]
    v130 = i8[65]
    v132 = i8[66]
    v134 = i8[67]
    v136 = i8[68]
    v138 = i8[69]
    v140 = i8[70]
    v142 = i8[71]
    v144 = i8[72]
    v146 = i8[73]
    v148 = i8[74]
    v150 = i8[75]
    v152 = i8[76]
    v154 = i8[77]
    v156 = i8[78]
    v158 = i8[79]
    v160 = i8[80]
    v162 = i8[81]
    v164 = i8[82]
    v166 = i8[83]
    v168 = i8[84]
    v170 = i8[85]
    v172 = i8[86]
    v174 = i8[87]
    v176 = i8[88]
    v178 = i8[89]
    v180 = i8[90]
    v182 = i8[91]
    v184 = i8[92]
    v186 = i8[93]
    v188 = i8[94]
    v190 = i8[95]
    v192 = i8[96]
    v194 = i8[97]
    v196 = i8[98]
    v198 = i8[99]
    return ca.Function('flexjac_wrench_api_fuse_clamped_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v14), ca.vertcat(v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22), ca.vertcat(v24), ca.vertcat(v26), ca.vertcat(v28), ca.vertcat(v30), ca.vertcat(v32), ca.vertcat(v34), ca.vertcat(v36), ca.vertcat(v38), ca.vertcat(v40), ca.vertcat(v42), ca.vertcat(v44), ca.vertcat(v46), ca.vertcat(v48), ca.vertcat(v50), ca.vertcat(v52), ca.vertcat(v54), ca.vertcat(v56), ca.vertcat(v58), ca.vertcat(v60), ca.vertcat(v62), ca.vertcat(v64), ca.vertcat(v66), ca.vertcat(v68), ca.vertcat(v70), ca.vertcat(v72), ca.vertcat(v74), ca.vertcat(v76), ca.vertcat(v78), ca.vertcat(v80), ca.vertcat(v82), ca.vertcat(v84, v86), ca.vertcat(v88, v90), ca.vertcat(v92), ca.vertcat(v94), ca.vertcat(v96), ca.vertcat(v98), ca.vertcat(v100), ca.vertcat(v102), ca.vertcat(v104), ca.vertcat(v106), ca.vertcat(v108), ca.vertcat(v110), ca.vertcat(v112), ca.vertcat(v114), ca.vertcat(v116), ca.vertcat(v118), ca.vertcat(v120), ca.vertcat(v122), ca.vertcat(v124), ca.vertcat(v126), ca.vertcat(v128), ca.vertcat(v130), ca.vertcat(v132), ca.vertcat(v134), ca.vertcat(v136), ca.vertcat(v138), ca.vertcat(v140), ca.vertcat(v142), ca.vertcat(v144), ca.vertcat(v146), ca.vertcat(v148), ca.vertcat(v150), ca.vertcat(v152), ca.vertcat(v154), ca.vertcat(v156), ca.vertcat(v158), ca.vertcat(v160), ca.vertcat(v162), ca.vertcat(v164), ca.vertcat(v166), ca.vertcat(v168), ca.vertcat(v170), ca.vertcat(v172), ca.vertcat(v174), ca.vertcat(v176), ca.vertcat(v178), ca.vertcat(v180), ca.vertcat(v182), ca.vertcat(v184), ca.vertcat(v186), ca.vertcat(v188), ca.vertcat(v190), ca.vertcat(v192), ca.vertcat(v194), ca.vertcat(v196), ca.vertcat(v198)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13', 'o14', 'o15', 'o16', 'o17', 'o18', 'o19', 'o20', 'o21', 'o22', 'o23', 'o24', 'o25', 'o26', 'o27', 'o28', 'o29', 'o30', 'o31', 'o32', 'o33', 'o34', 'o35', 'o36', 'o37', 'o38', 'o39', 'o40', 'o41', 'o42', 'o43', 'o44', 'o45', 'o46', 'o47', 'o48', 'o49', 'o50', 'o51', 'o52', 'o53', 'o54', 'o55', 'o56', 'o57', 'o58', 'o59', 'o60', 'o61', 'o62', 'o63', 'o64', 'o65', 'o66', 'o67', 'o68', 'o69', 'o70', 'o71', 'o72', 'o73', 'o74', 'o75', 'o76', 'o77', 'o78', 'o79', 'o80', 'o81', 'o82', 'o83', 'o84', 'o85', 'o86', 'o87', 'o88', 'o89', 'o90', 'o91', 'o92', 'o93', 'o94', 'o95', 'o96', 'o97'])


def _build_flexjac_wrench_api_information_clamped_outputs():
    """flexjac_wrench_api_information_clamped_outputs: 72 operations."""
    import casadi as ca

    i0 = ca.SX.sym('i0', 3, 1)
    i1 = ca.SX.sym('i1', 3, 1)
    i2 = ca.SX.sym('i2', 3, 1)
    i3 = ca.SX.sym('i3', 2, 1)
    i4 = ca.SX.sym('i4', 11, 1)
    i5 = ca.SX.sym('i5', 1, 1)
    i6 = ca.SX.sym('i6', 1, 1)
    i7 = ca.SX.sym('i7', 6, 1)
    i8 = ca.SX.sym('i8', 36, 1)
    v0 = i8[0]
    v2 = i8[1]
    v4 = i8[2]
    v6 = i8[3]
    v8 = i8[4]
    v10 = i8[5]
    v12 = i8[6]
    v14 = i8[7]
    v16 = i8[8]
    v18 = i8[9]
    v20 = i8[10]
    v22 = i8[11]
    v24 = i8[12]
    v26 = i8[13]
    v28 = i8[14]
    v30 = i8[15]
    v32 = i8[16]
    v34 = i8[17]
    v36 = i8[18]
    v38 = i8[19]
    v40 = i8[20]
    v42 = i8[21]
    v44 = i8[22]
    v46 = i8[23]
    v48 = i8[24]
    v50 = i8[25]
    v52 = i8[26]
    v54 = i8[27]
    v56 = i8[28]
    v58 = i8[29]
    v60 = i8[30]
    v62 = i8[31]
    v64 = i8[32]
    v66 = i8[33]
    v68 = i8[34]
    v70 = i8[35]
    return ca.Function('flexjac_wrench_api_information_clamped_outputs', [i0, i1, i2, i3, i4, i5, i6, i7, i8], [ca.vertcat(v0), ca.vertcat(v2), ca.vertcat(v4), ca.vertcat(v6), ca.vertcat(v8), ca.vertcat(v10), ca.vertcat(v12), ca.vertcat(v14), ca.vertcat(v16), ca.vertcat(v18), ca.vertcat(v20), ca.vertcat(v22), ca.vertcat(v24), ca.vertcat(v26), ca.vertcat(v28), ca.vertcat(v30), ca.vertcat(v32), ca.vertcat(v34), ca.vertcat(v36), ca.vertcat(v38), ca.vertcat(v40), ca.vertcat(v42), ca.vertcat(v44), ca.vertcat(v46), ca.vertcat(v48), ca.vertcat(v50), ca.vertcat(v52), ca.vertcat(v54), ca.vertcat(v56), ca.vertcat(v58), ca.vertcat(v60), ca.vertcat(v62), ca.vertcat(v64), ca.vertcat(v66), ca.vertcat(v68), ca.vertcat(v70)], ['i0', 'i1', 'i2', 'i3', 'i4', 'i5', 'i6', 'i7', 'i8'], ['o0', 'o1', 'o2', 'o3', 'o4', 'o5', 'o6', 'o7', 'o8', 'o9', 'o10', 'o11', 'o12', 'o13', 'o14', 'o15', 'o16', 'o17', 'o18', 'o19', 'o20', 'o21', 'o22', 'o23', 'o24', 'o25', 'o26', 'o27', 'o28', 'o29', 'o30', 'o31', 'o32', 'o33', 'o34', 'o35'])


_BUILDERS = {
    'flexjac_wrench_api_pinned_inversion_outputs': _build_flexjac_wrench_api_pinned_inversion_outputs,
    'flexjac_wrench_api_clamped_inversion_outputs': _build_flexjac_wrench_api_clamped_inversion_outputs,
    'flexjac_wrench_api_fuse_outputs': _build_flexjac_wrench_api_fuse_outputs,
    'flexjac_wrench_api_information_outputs': _build_flexjac_wrench_api_information_outputs,
    'flexjac_wrench_api_fuse_clamped_outputs': _build_flexjac_wrench_api_fuse_clamped_outputs,
    'flexjac_wrench_api_information_clamped_outputs': _build_flexjac_wrench_api_information_clamped_outputs,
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
    'flexjac_wrench_api_pinned_inversion': ('flexjac_wrench_pinned_inversion', None, [('wrist_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('length', 1, 1), ('ei', 1, 1)], 5, ('J', 'port_arc_length', 'port_force_over_ei', 'port_force', 'port_deflection', 'chord_angle', 'tip_position', 'tip_angle', 'tip_force_x', 'tip_force_y', 'tip_force_axial', 'wrist_angle_residual', 'residual_eq18', 'residual_force')),
    'flexjac_wrench_api_clamped_inversion': ('flexjac_wrench_clamped_inversion', None, [('wrist_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('length', 1, 1), ('ei', 1, 1)], 5, ('port_arc_length', 'port_force_over_ei', 'tip_force_over_ei', 'port_force', 'tip_force_normal', 'clamp_moment', 'tip_position', 'tip_angle', 'tip_force_x', 'tip_force_y', 'port_lateral_residual', 'port_deflection')),
    'flexjac_wrench_api_fuse': ('flexjac_wrench_fuse', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('weights', 11, 1), ('length', 1, 1), ('ei', 1, 1), ('start', 5, 1)], 8, ('x_w', 'y_w', 'chord_angle', 'port_arc_length', 'port_force_over_ei', 'J', 'info_00', 'info_01', 'info_02', 'info_03', 'info_04', 'info_10', 'info_11', 'info_12', 'info_13', 'info_14', 'info_20', 'info_21', 'info_22', 'info_23', 'info_24', 'info_30', 'info_31', 'info_32', 'info_33', 'info_34', 'info_40', 'info_41', 'info_42', 'info_43', 'info_44', 'dJ0_d0', 'dJ0_d1', 'dJ0_d2', 'dJ0_d3', 'dJ0_d4', 'dJ1_d0', 'dJ1_d1', 'dJ1_d2', 'dJ1_d3', 'dJ1_d4', 'dJ2_d0', 'dJ2_d1', 'dJ2_d2', 'dJ2_d3', 'dJ2_d4', 'dJ3_d0', 'dJ3_d1', 'dJ3_d2', 'dJ3_d3', 'dJ3_d4', 'port_position_estimate', 'tip_position', 'tip_angle', 'wrist_angle', 'port_force', 'dport_x_d0', 'dport_x_d1', 'dport_x_d2', 'dport_x_d3', 'dport_x_d4', 'dport_y_d0', 'dport_y_d1', 'dport_y_d2', 'dport_y_d3', 'dport_y_d4', 'dtip_x_d0', 'dtip_x_d1', 'dtip_x_d2', 'dtip_x_d3', 'dtip_x_d4', 'dtip_y_d0', 'dtip_y_d1', 'dtip_y_d2', 'dtip_y_d3', 'dtip_y_d4', 'dtip_angle_d0', 'dtip_angle_d1', 'dtip_angle_d2', 'dtip_angle_d3', 'dtip_angle_d4', 'dwrist_angle_d0', 'dwrist_angle_d1', 'dwrist_angle_d2', 'dwrist_angle_d3', 'dwrist_angle_d4', 'dport_force_d0', 'dport_force_d1', 'dport_force_d2', 'dport_force_d3', 'dport_force_d4', 'chi2', 'last_step')),
    'flexjac_wrench_api_information': ('flexjac_wrench_information', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('weights', 11, 1), ('length', 1, 1), ('ei', 1, 1), ('start', 5, 1)], 8, ('info_00', 'info_01', 'info_02', 'info_03', 'info_04', 'info_10', 'info_11', 'info_12', 'info_13', 'info_14', 'info_20', 'info_21', 'info_22', 'info_23', 'info_24', 'info_30', 'info_31', 'info_32', 'info_33', 'info_34', 'info_40', 'info_41', 'info_42', 'info_43', 'info_44')),
    'flexjac_wrench_api_fuse_clamped': ('flexjac_wrench_fuse_clamped', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('weights', 11, 1), ('length', 1, 1), ('ei', 1, 1), ('start', 6, 1)], 8, ('x_w', 'y_w', 'wrist_angle', 'port_arc_length', 'port_force_over_ei', 'tip_force_over_ei', 'info_00', 'info_01', 'info_02', 'info_03', 'info_04', 'info_05', 'info_10', 'info_11', 'info_12', 'info_13', 'info_14', 'info_15', 'info_20', 'info_21', 'info_22', 'info_23', 'info_24', 'info_25', 'info_30', 'info_31', 'info_32', 'info_33', 'info_34', 'info_35', 'info_40', 'info_41', 'info_42', 'info_43', 'info_44', 'info_45', 'info_50', 'info_51', 'info_52', 'info_53', 'info_54', 'info_55', 'port_position_estimate', 'tip_position', 'tip_angle', 'port_force', 'tip_force', 'clamp_moment', 'dport_x_d0', 'dport_x_d1', 'dport_x_d2', 'dport_x_d3', 'dport_x_d4', 'dport_x_d5', 'dport_y_d0', 'dport_y_d1', 'dport_y_d2', 'dport_y_d3', 'dport_y_d4', 'dport_y_d5', 'dtip_x_d0', 'dtip_x_d1', 'dtip_x_d2', 'dtip_x_d3', 'dtip_x_d4', 'dtip_x_d5', 'dtip_y_d0', 'dtip_y_d1', 'dtip_y_d2', 'dtip_y_d3', 'dtip_y_d4', 'dtip_y_d5', 'dtip_angle_d0', 'dtip_angle_d1', 'dtip_angle_d2', 'dtip_angle_d3', 'dtip_angle_d4', 'dtip_angle_d5', 'dport_force_d0', 'dport_force_d1', 'dport_force_d2', 'dport_force_d3', 'dport_force_d4', 'dport_force_d5', 'dtip_force_d0', 'dtip_force_d1', 'dtip_force_d2', 'dtip_force_d3', 'dtip_force_d4', 'dtip_force_d5', 'dclamp_moment_d0', 'dclamp_moment_d1', 'dclamp_moment_d2', 'dclamp_moment_d3', 'dclamp_moment_d4', 'dclamp_moment_d5', 'chi2', 'last_step')),
    'flexjac_wrench_api_information_clamped': ('flexjac_wrench_information_clamped', None, [('wrist_pose', 3, 1), ('tip_pose', 3, 1), ('wrist_wrench', 3, 1), ('port_position', 2, 1), ('weights', 11, 1), ('length', 1, 1), ('ei', 1, 1), ('start', 6, 1)], 8, ('info_00', 'info_01', 'info_02', 'info_03', 'info_04', 'info_05', 'info_10', 'info_11', 'info_12', 'info_13', 'info_14', 'info_15', 'info_20', 'info_21', 'info_22', 'info_23', 'info_24', 'info_25', 'info_30', 'info_31', 'info_32', 'info_33', 'info_34', 'info_35', 'info_40', 'info_41', 'info_42', 'info_43', 'info_44', 'info_45', 'info_50', 'info_51', 'info_52', 'info_53', 'info_54', 'info_55')),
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
