def r_doors_opening_beep_step_inside():
    """The same with punctuation and short pauses in between."""
    say(text="Doors opening.")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait(seconds=0.8)
    say(text="Please step inside!")
