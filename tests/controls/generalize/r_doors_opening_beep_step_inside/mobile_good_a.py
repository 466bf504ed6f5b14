def r_doors_opening_beep_step_inside():
    """The first phrase, a beep, the second phrase."""
    say(text="Doors opening")
    play_sound(sound="beep")
    wait(seconds=0.3)
    say(text="Please step inside")
