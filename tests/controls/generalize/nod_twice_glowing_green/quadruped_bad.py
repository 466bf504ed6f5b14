def nod_twice_glowing_green(pitch: float = 0.25):
    """Two body nods, then green LEDs (one after the other instead of together), then off."""
    for i in range(2):
        set_body_pose(pitch=pitch, speed_scale=0.7)
        stand(speed_scale=0.7)
    set_leds(color="green", pattern="solid", brightness=1.0)
    wait(seconds=1.5)
    leds_off()
