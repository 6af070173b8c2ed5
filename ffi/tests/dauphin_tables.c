// Boundary tables generated on the ground by host-sim (do not edit).
// command: host-sim boundary --rotor dauphin --preset calibrated --emit c
// rotor: dauphin
// preset: calibrated
// C_T range: 0.0024495383 .. 0.030858831 (8 nodes, uniform in sqrt(C_T))
// generator: host-sim 0.1.0
// CRC-32 (IEEE) of the contents: 0x3296b5cd

#include "vrs_monitor.h"

/* The boundary tables (see the header; the layout: vrs_monitor.h). */
const VrsBoundaryTables VRS_BOUNDARY_TABLES = { {
    /* header: magic "VRSB", layout version 1, 8 C_T nodes, 12 mu_bar nodes */
    0x42535256u, 0x00000001u, 0x00000008u, 0x0000000cu,
    /* rotor: radius_m 5.6, blades 4, solidity 0.083, lift_slope_per_rad 5.73, twist_rad -0.17802359, rotor_speed_rad_s 36.65 */
    0x40b33333u, 0x00000004u, 0x3da9fbe7u, 0x40b75c29u, 0xbe364bd1u, 0x4212999au,
    /* constants: k_gamma, nu_peak, eta_peak, core_radius, spacing_factor, axial_strength, in_plane_age_offset = 0.20305, 2.9754, -1.64238, 0.05021, 2.33458, 0.99998, 0.5 */
    0x3e4fec57u, 0x403e6cf4u, 0xbfd23982u, 0x3d4da900u, 0x401569c2u, 0x3f7ffeb0u, 0x3f000000u,
    /* C_T at the nodes: 0.0024495383, 0.0045586354, 0.0073175244, 0.010726205, 0.014784676, 0.01949294, 0.024850989, 0.030858831 */
    0x3b20886fu, 0x3b95609bu, 0x3befc7d8u, 0x3c2fbcf7u, 0x3c723b6du, 0x3c9fafa8u, 0x3ccb944du, 0x3cfccba9u,
    /* Warning (N = 2) at C_T 0.0024495383: mu_bar_max 0.65748286, closes; eta_entry -0.49972534, -0.5008973, -0.5044739, -0.5106629, -0.5196961, -0.5320375, -0.5483949, -0.56985474, -0.5980896, -0.63616323, -0.6926453, -0.85282314; eta_exit -1.4298525, -1.4258728, -1.4146913, -1.3969909, -1.3730774, -1.3430847, -1.3063538, -1.2612733, -1.2059631, -1.1375672, -1.0483583, -0.85282314 */
    0x3f2850ccu, 0x00000001u, 0xbeffdc00u, 0xbf003aceu, 0xbf012534u, 0xbf02baceu, 0xbf050aceu, 0xbf08339cu,
    0xbf0c639cu, 0xbf11e200u, 0xbf191c66u, 0xbf22db98u, 0xbf315134u, 0xbf5a529eu, 0xbfb70568u, 0xbfb68300u,
    0xbfb5149bu, 0xbfb2d099u, 0xbfafc100u, 0xbfabea33u, 0xbfa7369au, 0xbfa17167u, 0xbf9a5d00u, 0xbf919bcdu,
    0xbf86309bu, 0xbf5a529eu,
    /* Warning (N = 2) at C_T 0.0045586354: mu_bar_max 0.67674553, closes; eta_entry -0.52409065, -0.5251161, -0.5282289, -0.5336243, -0.54162, -0.55266726, -0.5675843, -0.5875062, -0.61387324, -0.64934695, -0.70203245, -0.8524393; eta_exit -1.4830263, -1.4766053, -1.4592836, -1.4335388, -1.4016297, -1.3637023, -1.3190979, -1.267096, -1.2059631, -1.1331726, -1.0421327, -0.8524393 */
    0x3f2d3f32u, 0x00000001u, 0xbf062aceu, 0xbf066e02u, 0xbf073a02u, 0xbf089b9au, 0xbf0aa79cu, 0xbf0d7b9au,
    0xbf114d34u, 0xbf1666ceu, 0xbf1d26ccu, 0xbf263b9au, 0xbf33b866u, 0xbf5a3976u, 0xbfbdd3ceu, 0xbfbd0167u,
    0xbfbac9ceu, 0xbfb77e33u, 0xbfb3689au, 0xbfae8dccu, 0xbfa8d833u, 0xbfa23034u, 0xbf9a5d00u, 0xbf910bcdu,
    0xbf85649bu, 0xbf5a3976u,
    /* Warning (N = 2) at C_T 0.0073175244: mu_bar_max 0.6815552, closes; eta_entry -0.5412537, -0.54219365, -0.54507446, -0.55011606, -0.55762327, -0.5679871, -0.58191526, -0.60045767, -0.6250305, -0.65823364, -0.70750105, -0.84968936; eta_exit -1.5088563, -1.4998597, -1.4765564, -1.4443787, -1.406244, -1.3625915, -1.3132752, -1.2572938, -1.1934997, -1.1197814, -1.0300722, -0.84968936 */
    0x3f2e7a67u, 0x00000001u, 0xbf0a8f9au, 0xbf0acd34u, 0xbf0b8a00u, 0xbf0cd468u, 0xbf0ec066u, 0xbf11679au,
    0xbf14f866u, 0xbf19b798u, 0xbf200200u, 0xbf288200u, 0xbf351ecau, 0xbf59853eu, 0xbfc12234u, 0xbfbffb67u,
    0xbfbcffcdu, 0xbfb8e167u, 0xbfb3ffceu, 0xbfae6966u, 0xbfa81967u, 0xbfa0ef01u, 0xbf98c499u, 0xbf8f54ffu,
    0xbf83d968u, 0xbf59853eu,
    /* Warning (N = 2) at C_T 0.010726205: mu_bar_max 0.679187, closes; eta_entry -0.5546448, -0.5554749, -0.5580627, -0.5626404, -0.5695617, -0.57919323, -0.59225464, -0.6098448, -0.63305056, -0.66455686, -0.7107239, -0.84461915; eta_exit -1.5230042, -1.5112611, -1.4822327, -1.4445496, -1.4012879, -1.3535706, -1.3009582, -1.2428163, -1.1781068, -1.1048524, -1.017499, -0.84461915 */
    0x3f2ddf33u, 0x00000001u, 0xbf0dfd34u, 0xbf0e339au, 0xbf0edd32u, 0xbf100934u, 0xbf11ceccu, 0xbf144602u,
    0xbf179e00u, 0xbf1c1ecau, 0xbf220f9au, 0xbf2a2066u, 0xbf35f200u, 0xbf5838f6u, 0xbfc2f1cdu, 0xbfc17101u,
    0xbfbdb9cdu, 0xbfb8e700u, 0xbfb35d67u, 0xbfad41cdu, 0xbfa685ccu, 0xbf9f149bu, 0xbf96cc34u, 0xbf8d6bceu,
    0xbf823d68u, 0xbf5838f6u,
    /* Warning (N = 2) at C_T 0.014784676: mu_bar_max 0.6737671, closes; eta_entry -0.5657532, -0.5664855, -0.568866, -0.5731385, -0.57948613, -0.5884217, -0.6007385, -0.617157, -0.6394348, -0.66937864, -0.7136779, -0.84036183; eta_exit -1.5315125, -1.5339782, -1.4823914, -1.4395813, -1.3921936, -1.3411561, -1.2862734, -1.2268739, -1.161908, -1.0896913, -1.0049746, -0.84036183 */
    0x3f2c7c00u, 0x00000001u, 0xbf10d534u, 0xbf110532u, 0xbf11a134u, 0xbf12b934u, 0xbf145934u, 0xbf16a2ceu,
    0xbf19ca00u, 0xbf1dfe00u, 0xbf23b200u, 0xbf2b5c66u, 0xbf36b398u, 0xbf5721f4u, 0xbfc4089au, 0xbfc45966u,
    0xbfbdbf00u, 0xbfb84433u, 0xbfb23366u, 0xbfabab01u, 0xbfa4a49bu, 0xbf9d0a34u, 0xbf94b967u, 0xbf8b7b01u,
    0xbf80a302u, 0xbf5721f4u,
    /* Warning (N = 2) at C_T 0.01949294: mu_bar_max 0.66663814, closes; eta_entry -0.57406616, -0.5748352, -0.57722783, -0.58141494, -0.58766484, -0.59628296, -0.60798943, -0.6235901, -0.644696, -0.6735413, -0.71603394, -0.83541024; eta_exit -1.5471008, -1.5369688, -1.4998597, -1.4321595, -1.3812317, -1.3276062, -1.2711122, -1.2109681, -1.1462705, -1.0755067, -0.9935242, -0.83541024 */
    0x3f2aa8ccu, 0x00000001u, 0xbf12f600u, 0xbf132866u, 0xbf13c534u, 0xbf14d79cu, 0xbf167134u, 0xbf18a600u,
    0xbf1ba532u, 0xbf1fa39au, 0xbf250accu, 0xbf2c6d34u, 0xbf374e00u, 0xbf55dd72u, 0xbfc60766u, 0xbfc4bb65u,
    0xbfbffb67u, 0xbfb75101u, 0xbfb0cc33u, 0xbfa9ef00u, 0xbfa2b3ceu, 0xbf9b0101u, 0xbf92b8feu, 0xbf89aa34u,
    0xbf7e579au, 0xbf55dd72u,
    /* Warning (N = 2) at C_T 0.024850989: mu_bar_max 0.6584838, closes; eta_entry -0.58103645, -0.581781, -0.58403933, -0.5880066, -0.59411013, -0.6026794, -0.61405635, -0.6289978, -0.6492249, -0.6768739, -0.71773076, -0.83347356; eta_exit -1.5448302, -1.535382, -1.4942688, -1.4236268, -1.3696104, -1.3139709, -1.2562929, -1.1958436, -1.1318054, -1.0626281, -0.98331916, -0.83347356 */
    0x3f289265u, 0x00000001u, 0xbf14beceu, 0xbf14ef9au, 0xbf15839au, 0xbf16879au, 0xbf18179au, 0xbf1a4932u,
    0xbf1d32ccu, 0xbf210600u, 0xbf26339au, 0xbf2d479cu, 0xbf37bd34u, 0xbf555e86u, 0xbfc5bcffu, 0xbfc48766u,
    0xbfbf4433u, 0xbfb63967u, 0xbfaf4f65u, 0xbfa83033u, 0xbfa0ce35u, 0xbf991167u, 0xbf90df00u, 0xbf880433u,
    0xbf7bbaceu, 0xbf555e86u,
    /* Warning (N = 2) at C_T 0.030858831: mu_bar_max 0.6498657, closes; eta_entry -0.5872376, -0.5880066, -0.5901917, -0.59403694, -0.59984744, -0.6080016, -0.61924434, -0.6338562, -0.6532532, -0.67990124, -0.7194519, -0.8317741; eta_exit -1.5430115, -1.5326599, -1.4869444, -1.4353455, -1.3809631, -1.300641, -1.2421204, -1.1816956, -1.1185485, -1.0509094, -0.97424924, -0.8317741 */
    0x3f265d99u, 0x00000001u, 0xbf165534u, 0xbf16879au, 0xbf1716ceu, 0xbf1812ceu, 0xbf198f9au, 0xbf1ba5feu,
    0xbf1e86ccu, 0xbf224466u, 0xbf273b9au, 0xbf2e0e02u, 0xbf382e00u, 0xbf54ef26u, 0xbfc58167u, 0xbfc42e33u,
    0xbfbe5432u, 0xbfb7b967u, 0xbfb0c366u, 0xbfa67b67u, 0xbf9efdcdu, 0xbf9741cdu, 0xbf8f2c99u, 0xbf868433u,
    0xbf796866u, 0xbf54ef26u,
    /* Caution (N = 3) at C_T 0.0024495383: mu_bar_max 1.0031128, closes; eta_entry -0.22824094, -0.23073119, -0.23820189, -0.2508606, -0.2690979, -0.2934998, -0.32481083, -0.3643982, -0.41430047, -0.47859496, -0.5675843, -0.791988; eta_exit -1.609479, -1.6066836, -1.5980898, -1.5820131, -1.555231, -1.5131776, -1.4525573, -1.3735657, -1.2792786, -1.1716248, -1.0447694, -0.791988 */
    0x3f806600u, 0x00000001u, 0xbe69b7feu, 0xbe6c44ccu, 0xbe73eb32u, 0xbe8070cdu, 0xbe89c733u, 0xbe96459bu,
    0xbea64d9bu, 0xbeba9267u, 0xbed41f31u, 0xbef50a66u, 0xbf114d34u, 0xbf4abfbau, 0xbfce0368u, 0xbfcda7cfu,
    0xbfcc8e35u, 0xbfca7f68u, 0xbfc711cfu, 0xbfc1afceu, 0xbfb9ed66u, 0xbfafd100u, 0xbfa3bf67u, 0xbf95f7cdu,
    0xbf85bb01u, 0xbf4abfbau,
    /* Caution (N = 3) at C_T 0.0045586354: mu_bar_max 0.9570435, closes; eta_entry -0.2996399, -0.30167848, -0.30785522, -0.31852418, -0.33405155, -0.35490113, -0.38198856, -0.416864, -0.46095577, -0.5180237, -0.5974182, -0.8042573; eta_exit -1.6442444, -1.6406189, -1.6298891, -1.6110414, -1.5815004, -1.5374206, -1.4749573, -1.3930846, -1.2939637, -1.1804138, -1.0497619, -0.8042573 */
    0x3f7500ceu, 0x00000001u, 0xbe996a67u, 0xbe9a759au, 0xbe9d9f33u, 0xbea3159au, 0xbeab08ceu, 0xbeb5b59au,
    0xbec39401u, 0xbed56f33u, 0xbeec0265u, 0xbf049d34u, 0xbf18f066u, 0xbf4de3ceu, 0xbfd2769au, 0xbfd1ffcdu,
    0xbfd0a035u, 0xbfce369bu, 0xbfca6e9bu, 0xbfc4ca33u, 0xbfbccb67u, 0xbfb25099u, 0xbfa5a09au, 0xbf9717cdu,
    0xbf865e99u, 0xbf4de3ceu,
    /* Caution (N = 3) at C_T 0.0073175244: mu_bar_max 0.91817635, closes; eta_entry -0.34917608, -0.35093388, -0.35626832, -0.36546022, -0.37891236, -0.3972107, -0.4212708, -0.45227662, -0.49196166, -0.54386604, -0.616632, -0.807199; eta_exit -1.6655946, -1.66131, -1.6487978, -1.6275331, -1.5950745, -1.5474182, -1.481012, -1.394879, -1.2915345, -1.174933, -1.0442567, -0.807199 */
    0x3f6b0d9bu, 0x00000001u, 0xbeb2c735u, 0xbeb3ad9bu, 0xbeb668cdu, 0xbebb1d9au, 0xbec200cdu, 0xbecb5f33u,
    0xbed7b0ceu, 0xbee790cdu, 0xbefbe266u, 0xbf0b3aceu, 0xbf1ddb98u, 0xbf4ea498u, 0xbfd53234u, 0xbfd4a5ceu,
    0xbfd30bceu, 0xbfd05301u, 0xbfcc2b67u, 0xbfc611cdu, 0xbfbd91cdu, 0xbfb28b65u, 0xbfa55101u, 0xbf966434u,
    0xbf85aa34u, 0xbf4ea498u,
    /* Caution (N = 3) at C_T 0.010726205: mu_bar_max 0.88428956, closes; eta_entry -0.38613895, -0.38768926, -0.39235234, -0.40032345, -0.41223752, -0.42879024, -0.4506042, -0.4786926, -0.5149231, -0.56303096, -0.63049924, -0.8087065; eta_exit -1.6795595, -1.674701, -1.660663, -1.6368712, -1.6006045, -1.5478576, -1.4758849, -1.3848329, -1.278888, -1.1623354, -1.0342836, -0.8087065 */
    0x3f6260cdu, 0x00000001u, 0xbec5b401u, 0xbec67f35u, 0xbec8e268u, 0xbeccf732u, 0xbed310ccu, 0xbedb8a65u,
    0xbee6b598u, 0xbef51732u, 0xbf03d200u, 0xbf1022ccu, 0xbf216866u, 0xbf4f0764u, 0xbfd6fbceu, 0xbfd65c9au,
    0xbfd4909bu, 0xbfd184ffu, 0xbfcce09cu, 0xbfc62033u, 0xbfbce9ccu, 0xbfb14234u, 0xbfa3b29au, 0xbf94c768u,
    0xbf846368u, 0xbf4f0764u,
    /* Caution (N = 3) at C_T 0.014784676: mu_bar_max 0.85372317, closes; eta_entry -0.4146667, -0.41609496, -0.42037964, -0.4276794, -0.4385315, -0.45344847, -0.4734924, -0.49957886, -0.5332093, -0.57770395, -0.640973, -0.80557287; eta_exit -1.6892029, -1.6838318, -1.6683289, -1.641681, -1.600519, -1.5413878, -1.46308, -1.368341, -1.2617493, -1.147235, -1.0231507, -0.80557287 */
    0x3f5a8d9au, 0x00000001u, 0xbed44f32u, 0xbed50a66u, 0xbed73c00u, 0xbedaf8cbu, 0xbee08733u, 0xbee82a66u,
    0xbef26d99u, 0xbeffc8cdu, 0xbf088068u, 0xbf13e468u, 0xbf2416ceu, 0xbf4e3a06u, 0xbfd837cdu, 0xbfd787cdu,
    0xbfd58bcdu, 0xbfd2229au, 0xbfccddceu, 0xbfc54c32u, 0xbfbb4635u, 0xbfaf25ccu, 0xbfa18100u, 0xbf92d899u,
    0xbf82f69au, 0xbf4e3a06u,
    /* Caution (N = 3) at C_T 0.01949294: mu_bar_max 0.82576907, closes; eta_entry -0.4366028, -0.43794557, -0.4420471, -0.44917604, -0.4596008, -0.47355345, -0.49209595, -0.516449, -0.5482118, -0.5901184, -0.6502625, -0.8057648; eta_exit -1.6961488, -1.6903136, -1.6732973, -1.6432191, -1.5961367, -1.5298645, -1.4454772, -1.348883, -1.2429749, -1.1316468, -1.0122498, -0.8057648 */
    0x3f53659au, 0x00000001u, 0xbedf8a67u, 0xbee03a67u, 0xbee253ffu, 0xbee5fa67u, 0xbeeb50ccu, 0xbef27599u,
    0xbefbf400u, 0xbf043600u, 0xbf0c579cu, 0xbf171200u, 0xbf26779au, 0xbf4e469au, 0xbfd91b67u, 0xbfd85c32u,
    0xbfd62e9bu, 0xbfd25501u, 0xbfcc4e35u, 0xbfc3d29au, 0xbfb90566u, 0xbfaca833u, 0xbf9f19cdu, 0xbf90d9cdu,
    0xbf819167u, 0xbf4e469au,
    /* Caution (N = 3) at C_T 0.024850989: mu_bar_max 0.79974365, closes; eta_entry -0.4552917, -0.4565002, -0.46027216, -0.46683958, -0.47662964, -0.49016726, -0.50772095, -0.5306581, -0.56082153, -0.600531, -0.6582215, -0.8065779; eta_exit -1.7013488, -1.6950744, -1.6811341, -1.6469544, -1.5885316, -1.5154847, -1.4272889, -1.3289368, -1.2246277, -1.1168029, -1.00235, -0.8065779 */
    0x3f4cbc00u, 0x00000001u, 0xbee91bfeu, 0xbee9ba65u, 0xbeeba8cbu, 0xbeef0599u, 0xbef408cdu, 0xbefaf734u,
    0xbf01fa00u, 0xbf07d936u, 0xbf0f9200u, 0xbf19bc66u, 0xbf288134u, 0xbf4e7be4u, 0xbfd9c5ccu, 0xbfd8f833u,
    0xbfd72f67u, 0xbfd2cf67u, 0xbfcb5501u, 0xbfc1fb67u, 0xbfb6b167u, 0xbfaa1a9au, 0xbf9cc09au, 0xbf8ef366u,
    0xbf804d01u, 0xbf4e7be4u,
    /* Caution (N = 3) at C_T 0.030858831: mu_bar_max 0.77525634, closes; eta_entry -0.47161257, -0.4727234, -0.47625124, -0.4823181, -0.49137574, -0.50413215, -0.5211122, -0.54299927, -0.5716858, -0.60964954, -0.6647645, -0.80882514; eta_exit -1.7053407, -1.698639, -1.6705872, -1.6569031, -1.5871766, -1.5146056, -1.4083192, -1.3097596, -1.2074767, -1.1031067, -0.9934386, -0.80882514 */
    0x3f467733u, 0x00000001u, 0xbef17734u, 0xbef208cdu, 0xbef3d734u, 0xbef6f266u, 0xbefb959au, 0xbf010eceu,
    0xbf05679cu, 0xbf0b0200u, 0xbf125a00u, 0xbf1c11feu, 0xbf2a2e02u, 0xbf4f0f2au, 0xbfda489bu, 0xbfd96d01u,
    0xbfd5d5cdu, 0xbfd41567u, 0xbfcb289au, 0xbfc1de99u, 0xbfb443ceu, 0xbfa7a634u, 0xbf9a8e99u, 0xbf8d329au,
    0xbf7e51feu, 0xbf4f0f2au,
    /* CRC-32 */
    0x3296b5cdu,
} };
