def r_four_nods_orange_pulse_out_with_last():
    """Four quicker nods with the orange pulse, switched off half a second after the last nod."""
    set_leds(color="orange", pattern="pulse", brightness=0.8)
    wait(seconds=0.2)
    for i in range(4):
        set_body_pose(pitch=0.3, speed_scale=1.0)
        stand(speed_scale=1.0)
    wait(seconds=0.5)
    leds_off()
