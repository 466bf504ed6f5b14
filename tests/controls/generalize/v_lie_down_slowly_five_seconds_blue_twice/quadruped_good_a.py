def v_lie_down_slowly_five_seconds_blue_twice():
    """Lie down at a quarter of the joint speed (about 5 s), then two blue flashes."""
    lie_down(speed_scale=0.25)
    for i in range(2):
        set_leds(color="blue", duration=0.4)
        wait(seconds=0.8)
