def x_happy_birthday_then_three_happy_sounds():
    """Only two happy sounds."""
    say(text="Happy birthday!")
    for i in range(2):
        play_sound(sound="happy")
        wait(seconds=1.1)
