def v_beep_for_each_day_of_week():
    """Seven beeps, half a second apart, no light."""
    for i in range(7):
        play_sound(sound="beep")
        wait(seconds=0.5)
