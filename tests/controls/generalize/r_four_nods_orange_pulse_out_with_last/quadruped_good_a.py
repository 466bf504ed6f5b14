def r_four_nods_orange_pulse_out_with_last():
    """Starts an orange pulse, nods four times, switches the light off."""
    set_leds(color="orange", pattern="pulse")
    for i in range(4):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
    leds_off()
