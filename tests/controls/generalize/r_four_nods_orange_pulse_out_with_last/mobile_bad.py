def r_four_nods_orange_pulse_out_with_last():
    """Four nods with the orange pulse, but the light is left on for three more seconds (wrong: it does not go out with the last nod)."""
    set_light(color="orange", pattern="pulse")
    for i in range(4):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    wait(seconds=3.0)
    lights_off()
