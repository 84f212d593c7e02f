"""The variable names the issues give are a contract: tests outside this project use them.
This checks every one of them exists with the causality the issues give."""
import pytest
from fmpy import read_model_description

CONTRACT = {
    "TensegrityAerostat": {
        "parameter": "structural_mass payload_mass design_volume volumetric_stiffness drag_coefficient "
                     "cross_section_area helium_gas_constant helium_kappa initial_helium_mass "
                     "initial_tank_helium_mass initial_altitude ground_altitude tendon_volume_slope "
                     "max_tendon_shortening atmosphere_model inflate_from_ground_tank ground_tank_volume "
                     "ground_tank_pressure nozzle_area",
        "input": "helium_transfer_rate tendon_shortening",
        # ground_tank_pressure is also listed as an output by the issue; FMI names are unique,
        # so the parameter keeps the name and the output is ground_tank_current_pressure.
        "output": "altitude vertical_velocity vertical_acceleration volume internal_pressure "
                  "pressure_difference helium_mass onboard_tank_helium_mass ground_tank_current_pressure "
                  "ambient_temperature ambient_pressure air_density gravity buoyancy drag weight released "
                  "inflation_time compression_work",
    },
    "BreakawayAerostat": {
        "parameter": "envelope_volume hull_length hull_diameter fin_area fin_area_inside_envelope fin_height "
                     "fin_root_chord fin_tip_chord fin_ac_from_nose fin_cp_from_nose hull_surface_area "
                     "wetted_area lateral_area all_up_mass payload_mass tether_linear_density tether_length "
                     "cg_height cg_from_nose cv_from_nose breakaway_altitude ground_altitude holes_bottom "
                     "holes_top hole_diameter hole_discharge_coefficient detection_delay valve_opening_time "
                     "hull_superpressure wind_profile descent_model terminate_on_landing burst_superpressure",
        "input": "wind_north wind_east",
        "output": "altitude north east drift vertical_velocity airspeed roll pitch yaw angle_of_attack "
                  "helium_mass gas_volume superpressure vent_rate valve_thrust phase landed max_altitude "
                  "apex_time landing_time impact_velocity burst",
    },
    "TensegrityMission": {
        "parameter": "variant max_transfer_rate upper_altitude lower_altitude service_altitude",
        "input": "altitude vertical_velocity helium_mass volume",
        "output": "helium_transfer_rate tendon_shortening stage",
    },
}
DEFAULTS = {
    "TensegrityAerostat": {"structural_mass": 11.222, "payload_mass": 3.950, "design_volume": 20.915,
                           "volumetric_stiffness": 14206, "helium_gas_constant": 2079.3, "helium_kappa": 1.66,
                           "initial_helium_mass": 2.537, "ground_tank_volume": 0.051,
                           "ground_tank_pressure": 3.0e7, "nozzle_area": 9.53e-8},
    "BreakawayAerostat": {"envelope_volume": 3500, "hull_length": 40, "hull_diameter": 13, "fin_area": 130,
                          "breakaway_altitude": 1000, "ground_altitude": 0, "holes_bottom": 5, "holes_top": 0,
                          "detection_delay": 10, "valve_opening_time": 5, "all_up_mass": 1750,
                          "cg_from_nose": 24.84, "cv_from_nose": 19.78},
}


@pytest.mark.parametrize("model", sorted(CONTRACT))
def test_every_contract_variable_exists_with_its_causality(model):
    from conftest import fmu_path

    md = read_model_description(fmu_path(model))
    by_name = {v.name: v for v in md.modelVariables}
    for causality, names in CONTRACT[model].items():
        for name in names.split():
            assert name in by_name, f"{model}: {name} missing"
            assert by_name[name].causality == causality, f"{model}: {name} is {by_name[name].causality}"
    for name, value in DEFAULTS.get(model, {}).items():
        assert float(by_name[name].start) == pytest.approx(value), name
