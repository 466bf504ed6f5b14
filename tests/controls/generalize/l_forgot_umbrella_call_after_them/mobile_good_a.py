def l_forgot_umbrella_call_after_them():
    """Calls out about the umbrella as soon as the customer sets off."""
    for i in range(60):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    say(text="Excuse me! You've left your umbrella!")
