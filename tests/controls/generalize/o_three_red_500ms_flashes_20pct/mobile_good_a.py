def o_three_red_500ms_flashes_20pct():
    """Three dim red flashes that switch themselves off after 500 ms, one every second."""
    for i in range(3):
        set_light(color="red", brightness=0.2, duration=0.5)
        wait(seconds=1.0)
