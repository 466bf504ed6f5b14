def r_alert_with_three_red_blinks():
    """Three red flashes by hand, with an alert sound on each."""
    for i in range(3):
        set_light(color="red")
        play_sound(sound="alert")
        wait(seconds=0.4)
        lights_off()
        wait(seconds=0.4)
