def i_classroom_wake_dim_pink():
    """A dim pink glow, then a slow stand."""
    set_leds(color="pink", brightness=0.3)
    stand(speed_scale=0.3)
    wait(seconds=1.0)
