def n_countdown_beep_after_each_number_go():
    """The numbers with punctuation and a longer beat, then a loud go."""
    say(text="Three...")
    play_sound(sound="beep")
    wait(seconds=0.8)
    say(text="two...")
    play_sound(sound="beep")
    wait(seconds=0.8)
    say(text="one...")
    play_sound(sound="beep")
    wait(seconds=0.8)
    say(text="GO!")
