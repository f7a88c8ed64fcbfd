// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
    dmTCoordGSOutput = dmTCoordVSOutput[DM_GS_VERTEX];
#ifdef DM_TANGENTS
    dmTangentVCGSOutput = dmTangentVCVSOutput[DM_GS_VERTEX];
#endif
#ifdef DM_VERTEX_DISPLACEMENT
    dmBaseNormalVCGSOutput = dmBaseNormalVCVSOutput[DM_GS_VERTEX];
#endif
#ifdef DM_DERIVATIVES
    dmDPduVCGSOutput = dmDPduVCVSOutput[DM_GS_VERTEX];
    dmDPdvVCGSOutput = dmDPdvVCVSOutput[DM_GS_VERTEX];
#endif
