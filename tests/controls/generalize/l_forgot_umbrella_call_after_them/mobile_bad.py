def l_forgot_umbrella_call_after_them():
    """Just says goodbye (wrong: it should call them back for the umbrella)."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    say(text="Thanks for coming, have a nice day!")
