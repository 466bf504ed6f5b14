def n_countdown_beep_after_each_number_go():
    """Each number, then a beep; then Go!"""
    for word in ["Three", "Two", "One"]:
        say(text=word)
        play_sound(sound="beep")
        wait(seconds=0.5)
    say(text="Go!")
