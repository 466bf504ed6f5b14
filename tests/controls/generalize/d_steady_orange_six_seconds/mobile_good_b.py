def d_steady_orange_six_seconds(seconds: float = 6.0):
    """Orange at 70 % brightness, held, then switched off by hand."""
    set_light(color="orange", pattern="solid", brightness=0.7)
    wait(seconds=seconds)
    lights_off()
