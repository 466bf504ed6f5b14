def nod_twice_glowing_green(pitch: float = 0.25, speed_scale: float = 0.7):
    """Green LEDs on, two body nods, LEDs off."""
    set_leds(color="green", pattern="solid", brightness=1.0)
    wait(seconds=0.2)
    for i in range(2):
        set_body_pose(pitch=pitch, speed_scale=speed_scale)
        stand(speed_scale=speed_scale)
    leds_off()
