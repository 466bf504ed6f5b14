def r_four_nods_orange_pulse_out_with_last():
    """Starts an orange pulse, nods four times, switches the light off."""
    set_light(color="orange", pattern="pulse")
    for i in range(4):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    lights_off()
