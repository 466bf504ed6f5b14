def v_sleep_tight_white_dims_out():
    """Speak in the background while stepping the white light down in ten steps, then off."""
    set_light(color="white", brightness=1.0)
    say(text="Sleep tight, see you in the morning", wait=False)
    for i in range(10):
        set_light(color="white", brightness=1.0 - 0.09 * i)
        wait(seconds=0.3)
    lights_off()
