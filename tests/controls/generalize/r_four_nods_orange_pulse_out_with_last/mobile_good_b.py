def r_four_nods_orange_pulse_out_with_last():
    """Four quicker nods with the orange pulse, switched off half a second after the last nod."""
    set_light(color="orange", pattern="pulse", brightness=0.8)
    wait(seconds=0.2)
    for i in range(4):
        tilt_head(angle=0.35, speed=2.0)
        tilt_head(angle=0.0, speed=2.0)
    wait(seconds=0.5)
    lights_off()
