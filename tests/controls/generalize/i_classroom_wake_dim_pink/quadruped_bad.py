def i_classroom_wake_dim_pink():
    """Stands up under a full-brightness pink (wrong: a dim pink)."""
    set_leds(color="pink", brightness=1.0)
    stand(speed_scale=0.3)
    wait(seconds=1.0)
