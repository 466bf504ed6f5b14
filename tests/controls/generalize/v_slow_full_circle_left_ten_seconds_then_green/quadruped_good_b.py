def v_slow_full_circle_left_ten_seconds_then_green():
    """Four slow quarter turns in a row, then a green flash switched off by hand."""
    for i in range(4):
        rotate(angle=math.pi / 2, speed=0.6)
    set_leds(color="green")
    wait(seconds=0.6)
    leds_off()
    wait(seconds=0.2)
